#!/usr/bin/env bash
# scripts/lib/cross-runner against stand-in cross compilers: one whose
# "program" the kernel cannot execute (an ELF header and nothing else, as an
# i686 binary is on a kernel without IA-32 emulation) must give "qemu"; one
# whose program runs must give "native"; the override and its validation.
set -euo pipefail
runner=${1:?usage: cross_runner_test.sh PATH/TO/cross-runner}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fails=0
expect() {  # expect WHAT GOT
  if [ "$1" = "$2" ]; then echo "ok: $3"; else echo "FAIL: $3: expected '$1', got '$2'"; fails=$((fails + 1)); fi
}
mkdir -p "$work/bin"
# nox-linux-gnu-gcc: writes a file the kernel refuses ("Exec format error").
cat > "$work/bin/nox-linux-gnu-gcc" <<'CC'
#!/usr/bin/env bash
while [ "$#" -gt 0 ]; do if [ "$1" = -o ]; then out=$2; shift; fi; shift; done
printf '\177ELF\001\001\001\000garbage' > "$out"; chmod +x "$out"
CC
# yes-linux-gnu-gcc: "builds" a program that runs and exits 0.
cat > "$work/bin/yes-linux-gnu-gcc" <<'CC'
#!/usr/bin/env bash
while [ "$#" -gt 0 ]; do if [ "$1" = -o ]; then out=$2; shift; fi; shift; done
cp /bin/true "$out"
CC
# bad-linux-gnu-gcc: no compiler that works.
printf '#!/usr/bin/env bash\necho "no such target" >&2\nexit 1\n' > "$work/bin/bad-linux-gnu-gcc"
chmod +x "$work/bin/"*
export PATH="$work/bin:$PATH"
unset NBVSCOUT_CROSS_RUNNER
expect qemu "$("$runner" nox-linux-gnu)" "a binary the kernel cannot execute falls back to qemu"
expect native "$("$runner" yes-linux-gnu)" "a binary the kernel executes runs natively"
expect qemu "$(NBVSCOUT_CROSS_RUNNER=qemu "$runner" yes-linux-gnu)" "NBVSCOUT_CROSS_RUNNER=qemu forces the fallback"
status=0; NBVSCOUT_CROSS_RUNNER=sometimes "$runner" yes-linux-gnu >/dev/null 2>"$work/err" || status=$?
expect 2 "$status" "a bad override exits 2"
grep -q "must be native or qemu" "$work/err" && echo "ok: it says why" || { echo "FAIL: no reason: $(cat "$work/err")"; fails=$((fails + 1)); }
status=0; "$runner" bad-linux-gnu >/dev/null 2>"$work/err" || status=$?
expect 2 "$status" "a cross compiler that fails exits 2"
if [ "$fails" -ne 0 ]; then echo "$fails check(s) failed"; exit 1; fi
echo "all cross-runner checks passed"
