# Shared by the timing scripts (sourced, not run): builds iglic, collects jobs, times them
# all in one hyperfine run (interleaved, whole process, median of RUNS) and prints each
# job's median with its ratio to the job it is compared with, and its peak memory (one
# run under GNU time). Jobs whose program is missing are left out with a note.
#
#   timing_setup [TARGET...]     build iglic (and TARGETs) in build/release; sets $iglic, $work
#   add NAME COMMAND [BASELINE]  a job; BASELINE names the job its ratio is taken against
#   run_timings RUNS             time the jobs and print the table
#
# IGLIC_BEFORE names an earlier iglic binary to time beside this one (before/after);
# IGLIC_PEER the numpy/matplotlib yardstick iglic_peer.py, with PEER_PYTHON its Python
# (default /usr/bin/python3). Needs hyperfine and GNU time (apt-get install hyperfine time).

timing_setup() {
  command -v hyperfine > /dev/null || { echo "needs hyperfine: apt-get install hyperfine" >&2; exit 1; }
  [ -x /usr/bin/time ] || { echo "needs GNU time: apt-get install time" >&2; exit 1; }
  cmake -S . -B build/release -DCMAKE_BUILD_TYPE=Release "${timing_cmake_options[@]}" > /dev/null
  cmake --build build/release -j "$(nproc)" --target iglic "$@" > /dev/null
  iglic=$PWD/build/release/iglic
  before=${IGLIC_BEFORE:-}
  if [ -n "$before" ] && [ ! -x "$before" ]; then
    echo "IGLIC_BEFORE: $before is not an executable" >&2
    exit 1
  fi
  peer_python=${PEER_PYTHON:-/usr/bin/python3}
  work=$(mktemp -d)
  trap 'rm -rf "$work"' EXIT
  names=() commands=() baselines=()
}

add() {
  names+=("$1")
  commands+=("$2")
  baselines+=("${3:-}")
}

run_timings() {
  local runs=$1 args=() i
  for i in "${!commands[@]}"; do args+=(-n "${names[$i]}" "${commands[$i]}"); done
  hyperfine -N --warmup 1 --runs "$runs" --export-json "$work/times.json" "${args[@]}" > /dev/null
  printf '%s\n' "${baselines[@]}" > "$work/baselines.txt"
  printf '%s\n' "${commands[@]}" > "$work/commands.txt"
  python3 - "$work/times.json" "$work/baselines.txt" "${timing_rows:-0}" "$work/peak.txt" \
    "$work/commands.txt" <<'PY'
import json, shlex, subprocess, sys
times = json.load(open(sys.argv[1]))["results"]
baselines = [line.rstrip("\n") for line in open(sys.argv[2])]
rows = int(sys.argv[3])
command_lines = [line.rstrip("\n") for line in open(sys.argv[5])]
# Peak memory: one more run of each, under GNU time, split into words as hyperfine -N does.
peaks = {}
for t, command_line in zip(times, command_lines):
    subprocess.run(["/usr/bin/time", "-f", "%M", "-o", sys.argv[4]] + shlex.split(command_line),
                   stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    peaks[t["command"]] = open(sys.argv[4]).read().split()[-1]
median = {t["command"]: t["median"] for t in times}
width = max(len(t["command"]) for t in times) + 2
head = f"{'job':<{width}}{'median':>10}{'min':>10}{'max':>10}{'peak RSS':>11}"
if rows: head += f"{'M rows/s':>10}"
print(head + "   ratio")
for t, base in zip(times, baselines):
    line = (f"{t['command']:<{width}}{t['median'] * 1e3:>8.1f}ms{t['min'] * 1e3:>8.1f}ms"
            f"{t['max'] * 1e3:>8.1f}ms{int(peaks.get(t['command'], '0') or 0) / 1024:>8.1f} MB")
    if rows: line += f"{rows / t['median'] / 1e6:>10.2f}"
    if base and base in median:
        line += f"   {t['median'] / median[base]:.2f} x {base}"
    print(line)
PY
}
