#!/bin/bash
# Round 14 (MODEL_CARD.md): round 9's last checkpoint (this folder's checkpoint.pt, 19,834 steps) trained on
# with round 9's recipe at --input-size 544x416, where round 9 itself scores higher on the thin classes
# without retraining (val_c AP50 0.781 -> 0.806). The 320x256 window is kept, so a step costs what round
# 9's did and the network sees the objects 1.2x larger. A warm restart: the copy's clock is set back 90
# minutes (the one-cycle curve restarts at 89 %, about 2e-4, cosine to 8e-5), best_ap50 reset so best.pt
# is chosen among the new epochs.   THREADS=1 ./train_round14.sh     (the same command again resumes it)
set -e
run=${RUN:-run_r14}
here=$(cd "$(dirname "$0")" && pwd)
export SMARTX_CACHE=/tmp/smartx_cache OMP_NUM_THREADS=${THREADS:-2} MKL_NUM_THREADS=${THREADS:-2} OMP_WAIT_POLICY=PASSIVE
cd /tmp/segwork   # the datasets of MODEL_CARD.md
if [ ! -e "$run/checkpoint.pt" ]; then
  mkdir -p "$run" && cp "$here/log.jsonl" "$run/"
  /work/main/.venv/bin/python - "$here/checkpoint.pt" "$run/checkpoint.pt" <<'PY'
import sys, torch
ck = torch.load(sys.argv[1], map_location="cpu", weights_only=False)
ck["train_state"].update(elapsed=ck["train_state"]["elapsed"] - 90 * 60, best_ap50=-1.0)
torch.save(ck, sys.argv[2])
PY
fi
/work/main/.venv/bin/smartx train-seg --data train_c --data train_d --data train_e --data train_f --val val_c \
  --out "$run" --encoder lite0 --depth --init imagenet --minutes 849 --epochs 80 --batch-size 8 --lr 4e-3 --seed 0 \
  --val-images 40 --threads ${THREADS:-2} --input-size 544x416 --crop 320x256 --class-balance 0.5 --offset-balance 0.5 --resume "$@"
