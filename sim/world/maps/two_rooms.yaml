# A small test floor plan (tests/offboard/explorer): two rooms of 3 m x 3.5 m and
# 2.9 m x 3.5 m inside 0.2 m walls, joined by a 1 m door in a 0.1 m
# partition at x = 3 m; 0.3 m of unknown around. Robot start: 1.5,1.75,0.
image: two_rooms.pgm
resolution: 0.05
origin: [-0.50, -0.50, 0.0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
