#!/bin/sh
# PID 1 of the canvm initramfs (busybox sh): loads the CAN modules, creates
# vcan0 through rtnetlink, runs every test binary in /tests, prints one
# result line on the serial console and powers off.
export PATH=/bin
export NBVSCOUT_REQUIRE_CAN=1 NBVSCOUT_CAN_INTERFACE=vcan0
mount -t proc proc /proc
mount -t sysfs sys /sys
mount -t devtmpfs dev /dev
result() {
  echo "NBVSCOUT-CANVM-RESULT: $1 boot_s=${boot_s:-none} uptime_s=$(cut -d' ' -f1 /proc/uptime) $2"
  poweroff -f
}
for m in can can-raw can-dev vcan; do
  insmod /lib/modules/$m.ko || result FAIL "insmod_$m"
done
nbvscout-vcan-up vcan0 || result FAIL "vcan0_not_created"
ip link set lo up
boot_s=$(cut -d' ' -f1 /proc/uptime)
echo "[canvm] vcan0 up, tests start at uptime $boot_s s"
passed=0
failed=""
for t in /tests/*; do
  name=${t##*/}
  echo "[canvm] running $name"
  if "$t" --gtest_brief=1 --gtest_color=no; then
    passed=$((passed + 1))
  else
    failed="$failed,$name"
  fi
done
if [ -z "$failed" ]; then
  result PASS "binaries_passed=$passed"
else
  result FAIL "binaries_passed=$passed failed=${failed#,}"
fi
