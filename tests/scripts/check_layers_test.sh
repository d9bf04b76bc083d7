#!/usr/bin/env bash
# scripts/check-layers on temporary copies of the source tree: the tree as it
# is passes; an upward #include planted in hal/ fails, naming the edge; a
# planted CMake link from hal/ to the explorer fails; a KNOWN entry for a
# violation that does not occur (one that has gone away) fails until KNOWN is
# shortened (the list only shrinks); a sim/ include from the NBV process's
# code is refused; the LMS protocol's library (defined next to its driver's)
# may not link hal/serial; a test folder that mirrors no code folder, or
# tests held in a folder whose code folder holds only subfolders, fail;
# a file that opens another folder's namespace, or a header that opens none
# of its own, fails.
set -euo pipefail
src=${1:?usage: check_layers_test.sh SOURCE_DIR}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fails=0
copy() {  # copy NAME: a fresh copy of the source tree without build trees
  mkdir -p "$work/$1"
  (cd "$src" && find . -path ./build -prune -o -path ./.git -prune -o -path '*/node_modules' -prune -o -type f -print0 |
    cpio -0pdm --quiet "$work/$1")
  echo "$work/$1"
}
check() {  # check EXPECTED_STATUS TREE PATTERN WHAT
  local status=0 out
  out=$(python3 "$2/scripts/check-layers" "$2" 2>&1) || status=$?
  if [ "$status" -ne "$1" ]; then echo "FAIL: $4: exit $status, expected $1"; echo "$out"; fails=$((fails + 1)); return; fi
  if [ -n "$3" ] && ! grep -q -- "$3" <<<"$out"; then echo "FAIL: $4: no line matching '$3'"; echo "$out"; fails=$((fails + 1)); return; fi
  echo "ok: $4"
}
clean=$(copy clean)
check 0 "$clean" "0 new, 0 stale), 0 namespace violations, 0 misplaced test folders" "the tree as it is passes"

up=$(copy upward)
printf '#include "onboard/app/onboard_loop.hpp"\n' >> "$up/hal/os/poller.cpp"
check 1 "$up" "VIOLATION: hal/os may not depend on onboard/app" "an upward include in hal/ fails"

link=$(copy link)
printf 'target_link_libraries(nbvscout_hal_os PUBLIC nbvscout_explorer)\n' >> "$link/hal/os/CMakeLists.txt"
check 1 "$link" "VIOLATION: hal/os may not depend on offboard/explorer" "an upward CMake link fails"

sim=$(copy sim)
printf '#include "sim/world/floor_plan.hpp"\n' >> "$sim/offboard/explorer/exploration_session.cpp"
check 1 "$sim" "VIOLATION: offboard/explorer may not depend on sim/world" "production code may not use sim/"

proto=$(copy proto)
sed -i 's/\(nbvscout_library(nbvscout_sick SOURCES [^)]*\))/\1 DEPS nbvscout_hal_serial)/' "$proto/onboard/sick/CMakeLists.txt"
check 1 "$proto" "VIOLATION: onboard/sick may not depend on hal/serial" "the pure protocol may not link hal/ (its driver may)"

misplaced=$(copy misplaced)
mkdir -p "$misplaced/tests/sick_link"
cp "$misplaced/tests/hal/serial/serial_port_test.cpp" "$misplaced/tests/sick_link/"
check 1 "$misplaced" "MISPLACED TESTS: tests/sick_link mirrors no code folder" "a test folder named loosely fails"
nested=$(copy nested)
mkdir -p "$nested/tests/hal/serial_link"
check 1 "$nested" "MISPLACED TESTS: tests/hal/serial_link mirrors no code folder" \
  "a test subfolder that names no code folder fails"
parent=$(copy parent)
mv "$parent/tests/hal/os/hal_os_test.cpp" "$parent/tests/onboard/hal_os_test.cpp"
check 1 "$parent" "MISPLACED TESTS: tests/onboard holds tests, but onboard/ holds no code of its own" \
  "tests held in tests/onboard itself (as hal/os's were) fail"

ns=$(copy namespace)
printf 'namespace nbvscout::net {\n}  // namespace nbvscout::net\n' >> "$ns/hal/os/poller.hpp"
check 1 "$ns" "NAMESPACE: hal/os/poller.hpp opens nbvscout::net; its folder's namespace is nbvscout::hal::os" \
  "a file that opens another folder's namespace fails"
own=$(copy own)
sed -i 's/nbvscout::hal::can/nbvscout::hal/' "$own/hal/can/can_bus.hpp"
check 1 "$own" "NAMESPACE: hal/can/can_bus.hpp opens no nbvscout::hal::can" "a header outside its folder's namespace fails"

gone=$(copy gone)
sed -i 's/^KNOWN = set()$/KNOWN = {("hal\/os", "offboard\/explorer")}/' "$gone/scripts/check-layers"
check 1 "$gone" "STALE: hal/os -> offboard/explorer" "a known violation that has gone must leave KNOWN"

if [ "$fails" -ne 0 ]; then echo "$fails check(s) failed"; exit 1; fi
echo "all check-layers checks passed"
