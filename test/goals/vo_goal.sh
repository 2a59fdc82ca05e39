#!/usr/bin/env bash
# The README's headline odometry figures as CTest checks (label `goals`): renders a flight with omni_sim, runs
# omnivo_run --eval on it and compares eval.json with the goal limits, printing the measured values.
#
#   vo_goal.sh render --sim OMNI_SIM --out DIR --scene NAME [--seed K] [--frames N]
#   vo_goal.sh check  --run OMNIVO_RUN --sequence DIR --out DIR [--imu] [--method M] [--align A]
#                     [--max NAME=LIMIT ...] [--max-abs NAME=LIMIT ...]
# NAME is an eval.json key (final_displacement_m, final_displacement_pct, scale_error, ate_rmse_m) or
# ate_pct (ATE RMSE in % of the path). `render` reuses DIR when it was rendered by the same omni_sim binary
# with the same arguments (a stamp file records both), so a warm ctest does not render again.
# Exit 0 all limits hold, 1 a limit is missed (the figures are printed), 2 bad use or a tool failed.
set -euo pipefail

die() { echo "vo_goal: $*" >&2; exit 2; }
[[ $# -ge 1 ]] || die "usage: vo_goal.sh render|check ..."
verb=$1; shift

sim="" run="" out="" scene="" seed=0 frames="" sequence="" method="" align="" imu=0
limits=()
while [[ $# -gt 0 ]]; do
  case $1 in
    --sim) sim=$2; shift 2 ;;
    --run) run=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    --scene) scene=$2; shift 2 ;;
    --seed) seed=$2; shift 2 ;;
    --frames) frames=$2; shift 2 ;;
    --sequence) sequence=$2; shift 2 ;;
    --method) method=$2; shift 2 ;;
    --align) align=$2; shift 2 ;;
    --imu) imu=1; shift ;;
    --max) limits+=("max $2"); shift 2 ;;
    --max-abs) limits+=("abs $2"); shift 2 ;;
    *) die "unknown option '$1'" ;;
  esac
done

render() {
  [[ -x $sim ]] || die "--sim '$sim' is not an executable"
  [[ -n $out && -n $scene ]] || die "render needs --out and --scene"
  local args=(--scene "$scene" --seed "$seed")
  [[ -n $frames ]] && args+=(--frames "$frames")
  local stamp
  stamp="$(stat -c '%s %Y' "$sim") ${args[*]}"
  if [[ -f $out/.vo_goal_stamp && "$(cat "$out/.vo_goal_stamp")" == "$stamp" ]]; then
    echo "vo_goal: $out is up to date (${args[*]})"
    return 0
  fi
  "$sim" "${args[@]}" --out "$out" --force >"$out.log" 2>&1 || die "omni_sim failed: $(tail -1 "$out.log")"
  echo "$stamp" >"$out/.vo_goal_stamp"
  echo "vo_goal: rendered $out (${args[*]})"
}

# value JSON KEY: the first number stored under KEY in the (flat part of the) eval.json
value() { { grep -o "\"$2\": *[-0-9.eE+]*" "$1" || true; } | head -1 | sed 's/.*: *//'; }

check() {
  [[ -x $run ]] || die "--run '$run' is not an executable"
  [[ -f $sequence/info/images.txt ]] || die "--sequence '$sequence' is not a rendered sequence (render first)"
  [[ -n $out ]] || die "check needs --out"
  [[ ${#limits[@]} -gt 0 ]] || die "check needs at least one --max or --max-abs"
  local args=(--sequence "$sequence" --out "$out" --eval --quiet --force)
  [[ $imu == 1 ]] && args+=(--imu)
  [[ -n $method ]] && args+=(--method "$method")
  [[ -n $align ]] && args+=(--align "$align")
  "$run" "${args[@]}" >"$out.log" 2>&1 || die "omnivo_run failed (exit $?): $(tail -1 "$out.log")"
  local json=$out/eval.json
  [[ -f $json ]] || die "omnivo_run wrote no $json"
  local path ate
  path=$(value "$json" path_length_m)
  ate=$(value "$json" ate_rmse_m)
  echo "vo_goal: ${args[*]}"
  echo "vo_goal: path $path m, ATE $ate m, final displacement $(value "$json" final_displacement_m) m" \
       "($(value "$json" final_displacement_pct) %), scale error $(value "$json" scale_error)"
  local failed=0 entry kind name limit measured
  for entry in "${limits[@]}"; do
    kind=${entry%% *}; entry=${entry#* }
    name=${entry%%=*}; limit=${entry#*=}
    if [[ $name == ate_pct ]]; then
      measured=$(awk -v a="$ate" -v p="$path" 'BEGIN { printf "%.6f", 100 * a / p }')
    else
      measured=$(value "$json" "$name")
    fi
    [[ -n $measured ]] || die "eval.json has no key '$name'"
    if awk -v m="$measured" -v l="$limit" -v k="$kind" \
         'BEGIN { if (k == "abs" && m < 0) m = -m; exit !(m <= l) }'; then
      echo "vo_goal: ok     $name = $measured (limit $([[ $kind == abs ]] && echo '|x| ')<= $limit)"
    else
      echo "vo_goal: MISSED $name = $measured (limit $([[ $kind == abs ]] && echo '|x| ')<= $limit)"
      failed=1
    fi
  done
  return $failed
}

case $verb in
  render) render ;;
  check) check ;;
  *) die "unknown verb '$verb' (render or check)" ;;
esac
