# Sourced by the Slurm tests: start_slurm DIR starts munged, slurmctld and slurmd on localhost
# with their state under DIR and exports SLURM_CONF; stop_slurm DIR stops exactly the daemons it
# started, by their pid files. Needs root (slurmd runs jobs as their user) and Debian's
# slurm-wlm and munge packages.

slurm_conf_template="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)/slurm.conf.in"

start_slurm() {
  local dir=$1
  mkdir -p "$dir/munge" "$dir/state" "$dir/spool"
  chmod 700 "$dir/munge"
  mungekey --create --keyfile="$dir/munge/munge.key" --force
  chmod 600 "$dir/munge/munge.key"
  munged --force --socket="$dir/munge/munge.socket" --key-file="$dir/munge/munge.key" \
    --pid-file="$dir/munge/munged.pid" --log-file="$dir/munge/munged.log" \
    --seed-file="$dir/munge/munged.seed"
  # Ports from the process id, so two test runs on one machine do not meet.
  local base=$((20000 + ($$ % 20000) * 2))
  local mem=$(( $(awk '/MemTotal/ {print int($2 / 1024)}' /proc/meminfo) / 2 ))
  sed -e "s|@DIR@|$dir|g" -e "s|@CTLD_PORT@|$base|g" -e "s|@D_PORT@|$((base + 1))|g" \
    -e "s|@MEM@|$mem|g" "$slurm_conf_template" > "$dir/slurm.conf"
  export SLURM_CONF="$dir/slurm.conf"
  slurmctld -i
  slurmd -N localhost
  local i
  for i in $(seq 1 120); do
    if sinfo -h -N -o '%T' 2>/dev/null | grep -Eq '^idle'; then
      return 0
    fi
    sleep 0.5
  done
  echo "slurm did not come up; slurmctld.log:" >&2
  tail -20 "$dir/slurmctld.log" >&2 || true
  tail -20 "$dir/slurmd.log" >&2 || true
  return 1
}

stop_slurm() {
  local dir=$1 pidfile pid i
  for pidfile in "$dir/slurmd.pid" "$dir/slurmctld.pid" "$dir/munge/munged.pid"; do
    [ -s "$pidfile" ] || continue
    pid=$(cat "$pidfile")
    kill "$pid" 2>/dev/null || continue
    for i in $(seq 1 50); do
      kill -0 "$pid" 2>/dev/null || break
      sleep 0.1
    done
    kill -9 "$pid" 2>/dev/null || true
  done
}
