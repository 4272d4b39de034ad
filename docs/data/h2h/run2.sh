#!/bin/bash
# usage: run.sh GENERATIONS POP "seeds" "arms"  -- runs sequentially, resuming if a checkpoint exists
cd /tmp/h2h
G=$1; P=$2; PAIRS=$3; while kill -0 19561 2>/dev/null; do sleep 2; done
mkdir -p /tmp/h2h-run/extra-g4 && mv /tmp/h2h-run/hyperneat-s1.* /tmp/h2h-run/extra-g4/ && echo "$(date -u +%T) moved the 4-generation hyperneat s1 run to extra-g4/ (budget cut to 3 generations)" >> /tmp/h2h-run/commands.txt
for pair in $PAIRS; do arm=${pair%:*}; seed=${pair#*:};
  case $arm in
    hyperneat) extra="";;
    novelty) extra="--search novelty";;
    supg) extra="--supg";;
    es) extra="--method es-hyperneat";;
  esac
  out=/tmp/h2h-run/$arm-s$seed.json
  s=$(date +%s.%N)
  if [ -f /tmp/h2h-run/$arm-s$seed.checkpoint.json ]; then
    cmd="npm run --silent cli -- train --resume /tmp/h2h-run/$arm-s$seed.checkpoint.json --generations $G --workers 2 --out $out"
  else
    cmd="npm run --silent cli -- train --task walk --settings src/evolution/recipes/walk-rest.settings.json --population $P --generations $G --seed $seed --workers 2 $extra --out $out"
  fi
  echo "$(date -u +%T) START $arm s$seed: $cmd" >> /tmp/h2h-run/commands.txt
  $cmd >> /tmp/h2h-run/$arm-s$seed.out 2>&1
  rc=$?
  e=$(date +%s.%N)
  echo "$(date -u +%T) END $arm s$seed G=$G rc=$rc wall=$(echo "$e - $s" | bc)" >> /tmp/h2h-run/commands.txt
  rcmd="npm run --silent cli -- replay $out --seconds 60 --json"
  s=$(date +%s.%N)
  $rcmd > /tmp/h2h-run/$arm-s$seed.replay60.json 2>> /tmp/h2h-run/$arm-s$seed.out
  rc=$?
  e=$(date +%s.%N)
  echo "$(date -u +%T) REPLAY $arm s$seed rc=$rc wall=$(echo "$e - $s" | bc): $rcmd" >> /tmp/h2h-run/commands.txt
done
