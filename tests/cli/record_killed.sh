#!/bin/sh
# vgyro-cli record killed with SIGKILL while its source is still open: the CSV it leaves
# must read back whole (the recorder appends whole lines every second).
#   record_killed.sh VGYRO_CLI CAPTURE.txt FORMAT
set -eu
cli="$1"
capture="$2"
format="$3"
rm -rf killed && mkdir killed
rm -f board.fifo && mkfifo board.fifo
(cat "$capture"; sleep 4) > board.fifo &
"$cli" record --port board.fifo --format "$format" -o killed > /dev/null &
recorder=$!
sleep 2.5
kill -9 "$recorder"
wait "$recorder" 2>/dev/null || true
"$cli" convert killed/vgyro-record-*.csv killed/back.csv
