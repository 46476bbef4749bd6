#!/bin/bash
# Runs one command against a real vcan bus: on the host if it has vcan0 (or can create it),
# otherwise inside Debian's user-mode Linux kernel (linux.uml), whose modules include can, can-raw,
# vcan and sch_netem (see shared/notes/vcan-anywhere.md). Prints which one was used.
#   vcan_run.sh [--timeout S] COMMAND [ARGS...]
# HGV_VCAN_MODE=auto|host|uml forces the choice. The command sees vcan0 and vcan1 (up, echo on so
# that tc netem acts on every frame) and HGV_VCAN=host|user-mode-linux. Exit status: the command's.
set -u
TIMEOUT=150
if [ "${1:-}" = "--timeout" ]; then TIMEOUT=$2; shift 2; fi
[ $# -ge 1 ] || { echo "usage: vcan_run.sh [--timeout S] COMMAND [ARGS...]" >&2; exit 2; }
MODE=${HGV_VCAN_MODE:-auto}

host_has_vcan() {
  /usr/bin/python3 - <<'PY' 2>/dev/null || return 1
import socket
socket.socket(socket.AF_CAN, socket.SOCK_RAW, socket.CAN_RAW).close()
PY
  for dev in vcan0 vcan1; do
    if ! ip link show "$dev" >/dev/null 2>&1; then
      modprobe vcan echo=1 2>/dev/null || modprobe vcan 2>/dev/null || true
      ip link add dev "$dev" type vcan 2>/dev/null || return 1
    fi
    ip link set up "$dev" 2>/dev/null || return 1
    # Without echo the CAN core loops frames back before the qdisc and tc netem has no effect.
    ip link show "$dev" | grep -q ECHO || return 1
  done
  modprobe sch_netem 2>/dev/null || true
  tc qdisc show dev vcan0 >/dev/null 2>&1 || return 1
  return 0
}

if [ "$MODE" = "host" ] || { [ "$MODE" = "auto" ] && host_has_vcan; }; then
  [ "$MODE" = "host" ] && { host_has_vcan || { echo "vcan: host has no usable vcan0" >&2; exit 1; }; }
  echo "vcan: host"
  export HGV_VCAN=host
  timeout --kill-after=5 "$TIMEOUT" "$@"
  exit $?
fi

UML=$(command -v linux.uml || true)
if [ -z "$UML" ]; then
  echo "vcan: no vcan on this host and no linux.uml (apt-get install user-mode-linux)" >&2
  exit 1
fi
MODULES=/usr/lib/uml/modules
KVER=$(ls "$MODULES" 2>/dev/null | head -1)
[ -n "$KVER" ] || { echo "vcan: $MODULES is empty (user-mode-linux modules missing)" >&2; exit 1; }

WORK=$(mktemp -d /tmp/hgv-vcan-XXXXXX)
[ -n "${HGV_VCAN_KEEP:-}" ] || trap 'rm -rf "$WORK"' EXIT
chmod 755 "$WORK"
CMD=$(printf '%q ' "$@")
{
  echo '#!/bin/sh'
  echo '# PID 1 of the user-mode Linux guest: vcan up, run the command, record its status.'
  echo 'export PATH=/usr/local/sbin:/usr/local/bin:/usr/sbin:/usr/bin:/sbin:/bin HOME=/root'
  echo 'export HGV_VCAN=user-mode-linux PYTHONDONTWRITEBYTECODE=1 LANG=C.UTF-8'
  printf 'export HGV_BUILD_DIR=%q\n' "${HGV_BUILD_DIR:-}"
  echo 'mount -t proc proc /proc; mount -t sysfs sys /sys'
  echo 'mkdir -p /dev/shm && mount -t tmpfs tmpfs /dev/shm'
  echo 'ip link set lo up'
  echo "M=$MODULES/\$(uname -r)/kernel"
  echo 'for m in net/can/can.ko net/can/can-raw.ko drivers/net/can/dev/can-dev.ko net/sched/sch_netem.ko; do insmod $M/$m; done'
  echo '# echo=1: the driver loops frames back after the qdisc, so netem delays and drops them.'
  echo 'insmod $M/drivers/net/can/vcan.ko echo=1'
  echo 'for d in vcan0 vcan1; do ip link add dev $d type vcan && ip link set up $d; done'
  printf 'cd %q\n' "$PWD"
  echo "timeout --kill-after=5 $TIMEOUT $CMD > $WORK/output.txt 2>&1"
  echo "echo \$? > $WORK/status"
  echo 'poweroff -f'
} > "$WORK/init.sh"
chmod 755 "$WORK/init.sh"

echo "vcan: user-mode-linux ($UML, kernel $KVER)"
START=$(date +%s.%N)
timeout --kill-after=5 $((TIMEOUT + 60)) "$UML" mem=768M root=/dev/root rootfstype=hostfs \
  rootflags=/ rw init="$WORK/init.sh" con=null con0=fd:0,fd:1 </dev/null >"$WORK/console.txt" 2>&1
UML_STATUS=$?
END=$(date +%s.%N)
[ -f "$WORK/output.txt" ] && cat "$WORK/output.txt"
if [ ! -f "$WORK/status" ]; then
  echo "vcan: the guest did not record a status (linux.uml exit $UML_STATUS); console tail:" >&2
  tail -20 "$WORK/console.txt" >&2
  exit 1
fi
STATUS=$(cat "$WORK/status")
awk -v a="$START" -v b="$END" -v s="$STATUS" 'BEGIN { printf "vcan: user-mode-linux guest ran %.1f s, command exit status %s\n", b - a, s }'
exit "$STATUS"
