#!/usr/bin/env bash
# A shell client of `mlei session` (docs/session.md): maximises -(x0 - 0.3)^2 - (x1 - 0.7)^2 over
# [0, 1]^2 in 12 trials, with bash's coproc and sed for the JSON. Run it again with the same folder
# after stopping it, and it resumes.
#   examples/session/box_client.sh DIR [MLEI]
set -euo pipefail
dir=${1:?usage: box_client.sh DIR [MLEI]}
mlei=${2:-mlei}
if [ -f "$dir/session.json" ]; then
  coproc SESSION { "$mlei" session --dir "$dir" --resume; }
else
  coproc SESSION { "$mlei" session --dir "$dir" --lower 0,0 --upper 1,1; }
fi
exec 3>&"${SESSION[1]}" 4<&"${SESSION[0]}"  # a coproc's own descriptors are closed in $(...) subshells
call() {  # call JSON: prints the response line
  echo "$1" >&3
  local line
  read -r line <&4
  echo "$line"
}
trials=$(call '{"op":"status"}' | sed -n 's/.*"trials":\([0-9]*\).*/\1/p')
while [ "$trials" -lt 12 ]; do
  trial=$(call '{"op":"ask"}')
  id=$(echo "$trial" | sed -n 's/.*"id":\([0-9]*\).*/\1/p')
  x=$(echo "$trial" | sed -n 's/.*"x":\[\([^]]*\)\].*/\1/p')
  reward=$(echo "$x" | awk -F, '{ printf "%.17g", -($1 - 0.3)^2 - ($2 - 0.7)^2 }')
  call "{\"op\":\"tell\",\"id\":$id,\"reward\":$reward}" > /dev/null
  echo "trial $id: x = ($x), reward $reward"
  trials=$id
done
call '{"op":"best"}'
