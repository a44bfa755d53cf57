#!/usr/bin/env bash
# A throwaway PostgreSQL server for the queue's tests and benchmark, in a folder of its own:
#   pg_server.sh start DIR [BINDIR]    initdb into DIR/data (once), start it on a Unix socket in DIR
#   pg_server.sh stop DIR [BINDIR]     stop it, keeping its data (a restart test starts it again)
#   pg_server.sh destroy DIR [BINDIR]  stop it and remove DIR
# Connect with postgresql://postgres@/postgres?host=DIR. No TCP port, so servers in different
# folders never collide. BINDIR defaults to Debian's newest /usr/lib/postgresql/N/bin. initdb
# refuses to run as root, so as root the server runs as the `postgres` user (Debian's package
# creates it).
set -euo pipefail
cmd=${1:?start, stop or destroy}
dir=$(realpath -m "${2:?the folder of the server}")
bin=${3:-}
if [ -z "$bin" ]; then
  bin=$(ls -d /usr/lib/postgresql/*/bin 2>/dev/null | sort -V | tail -n 1 || true)
fi
if [ ! -x "$bin/initdb" ] || [ ! -x "$bin/pg_ctl" ]; then
  echo "pg_server: no PostgreSQL server binaries in '${bin}' (apt-get install postgresql)" >&2
  exit 1
fi
as_owner() {
  if [ "$(id -u)" -eq 0 ]; then runuser -u postgres -- "$@"; else "$@"; fi
}
running() { [ -f "$dir/data/postmaster.pid" ] && as_owner "$bin/pg_ctl" -D "$dir/data" status >/dev/null 2>&1; }

case $cmd in
start)
  mkdir -p "$dir"
  [ "$(id -u)" -eq 0 ] && chown postgres: "$dir"
  if [ ! -f "$dir/data/PG_VERSION" ]; then
    if ! as_owner "$bin/initdb" -D "$dir/data" -U postgres --auth=trust -E UTF8 --no-sync \
        >"$dir/initdb.log" 2>&1; then
      cat "$dir/initdb.log" >&2
      exit 1
    fi
  fi
  # A server left running by a run that crashed is stopped first.
  if running; then as_owner "$bin/pg_ctl" -D "$dir/data" -m immediate -w stop >/dev/null; fi
  # Durability is the test's subject only across a clean stop and start, so fsync is off: fast.
  if ! as_owner "$bin/pg_ctl" -D "$dir/data" -l "$dir/server.log" -w -t 60 -o \
      "-c listen_addresses='' -c unix_socket_directories='$dir' -c fsync=off -c full_page_writes=off -c max_connections=150 -c shared_buffers=16MB" \
      start >/dev/null; then
    cat "$dir/server.log" >&2
    exit 1
  fi
  ;;
stop)
  if running; then as_owner "$bin/pg_ctl" -D "$dir/data" -m fast -w stop >/dev/null; fi
  ;;
destroy)
  if running; then as_owner "$bin/pg_ctl" -D "$dir/data" -m fast -w stop >/dev/null; fi
  rm -rf "$dir"
  ;;
*)
  echo "pg_server: unknown command '$cmd' (start, stop or destroy)" >&2
  exit 2
  ;;
esac
