#!/usr/bin/env bash
# Measures `.ci/run` as on a fresh machine: a new Debian 12 (bookworm) root made by debootstrap (minbase plus git and python3,
# so it has fewer packages than a fresh CI machine: the figure is an upper bound), a fresh clone of COMMIT, an empty
# ccache, no build folders. Prints the wall time of the whole run (package installs included) and keeps the log.
#   usage: scripts/measure_cold_ci.sh [COMMIT]      (default HEAD; run as root on the host)
#   COLD_ROOT   (default /work/cold/root; made once by debootstrap, copied fresh for every run)
#   COLD_KEEP=1 keeps the used root afterwards (for a look at the build folders)
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
COMMIT="$(git -C "$ROOT" rev-parse "${1:-HEAD}")" || { echo "measure_cold_ci: unknown commit '${1:-HEAD}'" >&2; exit 2; }
[[ $(id -u) == 0 ]] || { echo "measure_cold_ci: needs root (debootstrap, chroot, mounts)" >&2; exit 2; }
BASE="${COLD_ROOT:-/work/cold/root}"
RUN="$BASE.run"
LOG="$(dirname "$BASE")/cold_ci_${COMMIT:0:7}.log"

make_base() {
  command -v debootstrap >/dev/null || apt-get install -y -qq debootstrap >/dev/null
  debootstrap --variant=minbase --include=git,ca-certificates,python3 bookworm "$BASE" http://deb.debian.org/debian
  # The same archive and apt settings as the host (a CI machine has them too).
  rm -f "$BASE/etc/apt/sources.list"
  cp /etc/apt/sources.list.d/debian.sources "$BASE/etc/apt/sources.list.d/"
  cp /etc/apt/apt.conf.d/99artifact-registry /etc/apt/apt.conf.d/99farm-no-dep11 "$BASE/etc/apt/apt.conf.d/" 2>/dev/null || true
}
# Every log line with the wall-clock time it was printed at, so the phases' times can be read off the log.
stamp_lines() {
  local line
  while IFS= read -r line; do printf '%(%H:%M:%S)T %s\n' -1 "$line"; done
}
unmount_run() {
  for m in dev/pts dev proc sys; do umount -l "$RUN/$m" 2>/dev/null || true; done
}
[[ -d $BASE/usr/bin ]] || make_base
unmount_run
rm -rf "$RUN"
cp -a "$BASE" "$RUN"
cp /etc/resolv.conf "$RUN/etc/"
trap unmount_run EXIT
mount -t proc proc "$RUN/proc"
mount -t sysfs sys "$RUN/sys"
mount --bind /dev "$RUN/dev"
mount --bind /dev/pts "$RUN/dev/pts"
git clone -q "$ROOT" "$RUN/ci/robovision"
git -C "$RUN/ci/robovision" checkout -q "$COMMIT"
echo "measure_cold_ci: $COMMIT in $RUN, log $LOG"
start=$(date +%s)
set +e
chroot "$RUN" /usr/bin/env -i HOME=/root PATH=/usr/local/sbin:/usr/local/bin:/usr/sbin:/usr/bin:/sbin:/bin \
  LANG=C.UTF-8 CI=true bash -c 'cd /ci/robovision && bash .ci/run' 2>&1 | stamp_lines >"$LOG"
rc=${PIPESTATUS[0]}
set -e
end=$(date +%s)
printf 'measure_cold_ci: .ci/run exit %d, wall %d min %02d s (%s, %d cores, load average at the end: %s)\n' \
  "$rc" $(((end - start) / 60)) $(((end - start) % 60)) "${COMMIT:0:7}" "$(nproc)" "$(cut -d' ' -f1-3 /proc/loadavg)" | tee -a "$LOG"
unmount_run
[[ ${COLD_KEEP:-0} == 1 ]] || rm -rf "$RUN"
exit "$rc"
