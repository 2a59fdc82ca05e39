#!/bin/sh
# CTest fixture for the ROS tests: a private ROS master on 127.0.0.1 and a free port.
#   ros_fixture.sh start STATE_DIR         starts `rosmaster --core -p PORT`, waits until it answers, records
#                                          STATE_DIR/pid and STATE_DIR/uri
#   ros_fixture.sh run STATE_DIR CMD ARGS  runs CMD with ROS_MASTER_URI, ROS_IP, ROS_HOME and ROS_LOG_DIR set
#                                          for that master (CTest fixes the environment at configure time; the
#                                          port is only known at run time)
#   ros_fixture.sh stop STATE_DIR          stops the master by its recorded pid (SIGTERM, then SIGKILL)
set -eu
PY=/usr/bin/python3   # the ROS Python modules are in Debian's python, not in a pyenv one
action=${1:?usage: ros_fixture.sh start|run|stop STATE_DIR [CMD ARGS]}
state=${2:?usage: ros_fixture.sh start|run|stop STATE_DIR [CMD ARGS]}

is_our_master() {  # pid file holds a live rosmaster process
  [ -f "$state/pid" ] || return 1
  pid=$(cat "$state/pid")
  [ -r "/proc/$pid/cmdline" ] && tr '\0' ' ' < "/proc/$pid/cmdline" | grep -q rosmaster
}

stop_master() {
  if is_our_master; then
    pid=$(cat "$state/pid")
    kill -TERM "$pid" 2>/dev/null || true
    i=0
    while kill -0 "$pid" 2>/dev/null && [ $i -lt 50 ]; do sleep 0.1; i=$((i + 1)); done
    if kill -0 "$pid" 2>/dev/null; then kill -KILL "$pid" 2>/dev/null || true; fi
    echo "ros_fixture: stopped rosmaster pid $pid"
  fi
  rm -f "$state/pid" "$state/uri"
}

answers() {  # the master at $1 answers getPid with the pid $2 (so it is ours, not another one on that port)
  "$PY" - "$1" "$2" <<'PYEOF'
import sys, xmlrpc.client
try:
    code, _, pid = xmlrpc.client.ServerProxy(sys.argv[1]).getPid('/ros_fixture')
    sys.exit(0 if code == 1 and pid == int(sys.argv[2]) else 1)
except Exception:
    sys.exit(1)
PYEOF
}

start_master() {
  stop_master  # a master left by an interrupted run
  mkdir -p "$state/home" "$state/log"
  for attempt in 1 2 3; do
    port=$("$PY" -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')
    uri="http://127.0.0.1:$port/"
    ROS_IP=127.0.0.1 ROS_HOME="$state/home" ROS_LOG_DIR="$state/log" \
      rosmaster --core -p "$port" > "$state/log/rosmaster.out" 2>&1 &
    pid=$!
    echo "$pid" > "$state/pid"
    i=0
    while [ $i -lt 100 ]; do
      if answers "$uri" "$pid"; then
        echo "$uri" > "$state/uri"
        echo "ros_fixture: rosmaster pid $pid at $uri"
        return 0
      fi
      kill -0 "$pid" 2>/dev/null || break  # it died (port taken meanwhile): try another port
      sleep 0.1
      i=$((i + 1))
    done
    stop_master
  done
  echo "ros_fixture: rosmaster did not start (see $state/log/rosmaster.out)" >&2
  exit 1
}

case "$action" in
  start) start_master ;;
  stop) stop_master ;;
  run)
    shift 2
    [ -f "$state/uri" ] || { echo "ros_fixture: no master recorded in $state (run start first)" >&2; exit 1; }
    ROS_MASTER_URI=$(cat "$state/uri") ROS_IP=127.0.0.1 ROS_HOME="$state/home" ROS_LOG_DIR="$state/log" exec "$@" ;;
  *) echo "ros_fixture: unknown action '$action' (start|run|stop)" >&2; exit 2 ;;
esac
