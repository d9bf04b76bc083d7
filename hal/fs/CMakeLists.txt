# hal/fs: regular files: for the offboard journal an append-only file made
# durable with fdatasync and whole-file reads for replay; for both programs
# the owner-only read of the link's key file.
nbvscout_library(nbvscout_fs SOURCES file_status.cpp append_file.cpp read_whole_file.cpp read_private_file.cpp)
