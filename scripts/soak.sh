#!/usr/bin/env bash
# Soak test of aura-server on loopback (not part of the suite): starts a server on the built
# cast, drives it with aura-load period after period, and prints one line per period:
# latency percentiles, frames sent / answered / dropped, the server's resident memory and its
# open file descriptors. Ends by itself after --minutes and stops the server it started.
#
# Usage: scripts/soak.sh [--minutes 30] [--period-s 60] [--streams 16] [--fps 30]
#                        [--scene hug] [--assets out/cast] [--out out/soak]
# Writes OUT/periods.jsonl (one aura-load --json report per period, with rss_kb and fds
# added) and OUT/server.log.
set -euo pipefail
cd "$(dirname "$0")/.."

minutes=30 period_s=60 streams=16 fps=30 scene=hug assets=out/cast out=out/soak
while [ $# -gt 0 ]; do
  case "$1" in
    --minutes) minutes=$2; shift 2 ;;
    --period-s) period_s=$2; shift 2 ;;
    --streams) streams=$2; shift 2 ;;
    --fps) fps=$2; shift 2 ;;
    --scene) scene=$2; shift 2 ;;
    --assets) assets=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    -h|--help) sed -n '2,10p' "$0"; exit 0 ;;
    *) echo "soak: unknown option $1 (see --help)" >&2; exit 2 ;;
  esac
done

bin=build/bin
if [ ! -x "$bin/aura-server" ] || [ ! -x "$bin/aura-load" ]; then bash scripts/build.sh; fi
mkdir -p "$out"
if ! ls "$assets"/*.aura > /dev/null 2>&1; then "$bin/aura-build" cast --out "$assets"; fi

"$bin/aura-server" --listen 127.0.0.1:0 --assets "$assets" --no-build-cast \
  --max-streams $((streams + 4)) > "$out/server.log" 2>&1 &
server_pid=$!
trap 'kill "$server_pid" 2> /dev/null || true; wait "$server_pid" 2> /dev/null || true' EXIT

port=""
for _ in $(seq 1 300); do
  port=$(grep -o "listening on port [0-9]*" "$out/server.log" | grep -o "[0-9]*$" || true)
  [ -n "$port" ] && break
  kill -0 "$server_pid" 2> /dev/null || { echo "soak: server exited:" >&2; cat "$out/server.log" >&2; exit 1; }
  sleep 0.1
done
[ -n "$port" ] || { echo "soak: server did not start in 30 s" >&2; exit 1; }

periods=$(( (minutes * 60 + period_s - 1) / period_s ))
echo "soak: server pid $server_pid on 127.0.0.1:$port; $periods periods of $period_s s," \
  "$streams x $fps fps, scene $scene"
printf '%-7s %9s %9s %9s %9s %8s %8s %8s %9s %5s\n' period p50_ms p95_ms p99_ms max_ms \
  sent answered dropped rss_mb fds
: > "$out/periods.jsonl"
for period in $(seq 1 "$periods"); do
  report=$("$bin/aura-load" --target "127.0.0.1:$port" --streams "$streams" --fps "$fps" \
    --seconds "$period_s" --scene "$scene" --scene-assets "$assets" \
    --scene-dir "$out/scenes" --json 2> /dev/null) || {
    echo "soak: aura-load failed in period $period" >&2
    exit 1
  }
  rss_kb=$(awk '/^VmRSS:/ {print $2}' "/proc/$server_pid/status")
  fds=$(ls "/proc/$server_pid/fd" | wc -l)
  line=$(/usr/bin/python3 -c '
import json, sys
r = json.loads(sys.argv[1]); r["period"] = int(sys.argv[2])
r["rss_kb"] = int(sys.argv[3]); r["fds"] = int(sys.argv[4])
print(json.dumps(r, sort_keys=True))' "$report" "$period" "$rss_kb" "$fds")
  echo "$line" >> "$out/periods.jsonl"
  /usr/bin/python3 -c '
import json, sys
r = json.loads(sys.argv[1]); l = r["latency_ms"]
print("%-7d %9.2f %9.2f %9.2f %9.2f %8d %8d %8d %9.1f %5d" % (r["period"], l["p50_ms"],
      l["p95_ms"], l["p99_ms"], l["max_ms"], r["frames_sent"], r["frames_received"],
      r["frames_dropped"], r["rss_kb"] / 1024.0, r["fds"]))' "$line"
done
/usr/bin/python3 -c '
import json, sys
rows = [json.loads(l) for l in open(sys.argv[1])]
sent = sum(r["frames_sent"] for r in rows); answered = sum(r["frames_received"] for r in rows)
dropped = sum(r["frames_dropped"] for r in rows)
print("soak: %d frames sent, %d answered, %d dropped (%.2f %%); RSS %.1f -> %.1f MB; fds %d -> %d"
      % (sent, answered, dropped, 100.0 * dropped / max(sent, 1), rows[0]["rss_kb"] / 1024.0,
         rows[-1]["rss_kb"] / 1024.0, rows[0]["fds"], rows[-1]["fds"]))' "$out/periods.jsonl"
