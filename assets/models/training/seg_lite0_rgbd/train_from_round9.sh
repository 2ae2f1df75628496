#!/bin/bash
# Rounds 12-14 (not shipped; MODEL_CARD.md): round 9's last checkpoint (this folder's checkpoint.pt,
# 19,834 steps) trained on with round 9's recipe, optionally one more dataset beside train_c..f, as a
# warm restart: the copy's clock is set back SET_BACK minutes (80: its one-cycle curve restarts at 91 %,
# about 1.7e-4, cosine to 8e-5) and its best_ap50 to -1, so best.pt is chosen among the new epochs.
# train-seg options after it override round 9's (the last of an option wins).
#   round 12: THREADS=1 ./train_from_round9.sh run_r12 train_m      # MuJoCo renders (seed 1011), 25 % of the views
#   round 13: THREADS=1 ./train_from_round9.sh run_r13 train_thin   # make-dataset --favour (seed 1021), model card "Data"
#   round 14: ./train_round14.sh                                    # at 544x416
# The same command again resumes the run.
set -e
run=${1:?usage: train_from_round9.sh RUN [DATASET] [train-seg options]}; shift
extra=()
if [ $# -gt 0 ] && [ "${1#-}" = "$1" ]; then extra=(--data "$1"); shift; fi
here=$(cd "$(dirname "$0")" && pwd)
export OMP_NUM_THREADS=${THREADS:-2} MKL_NUM_THREADS=${THREADS:-2} OMP_WAIT_POLICY=PASSIVE
. "$(dirname "$0")/../env.sh"  # cd $SEGWORK: the datasets of MODEL_CARD.md
if [ ! -e "$run/checkpoint.pt" ]; then
  mkdir -p "$run" && cp "$here/log.jsonl" "$run/"
  python - "$here/checkpoint.pt" "$run/checkpoint.pt" "${SET_BACK:-80}" <<'PY'
import sys, torch
ck = torch.load(sys.argv[1], map_location="cpu", weights_only=False)
ck["train_state"].update(elapsed=ck["train_state"]["elapsed"] - float(sys.argv[3]) * 60, best_ap50=-1.0)
torch.save(ck, sys.argv[2])
PY
fi
smartx train-seg --data train_c --data train_d --data train_e --data train_f "${extra[@]}" --val val_c \
  --out "$run" --encoder lite0 --depth --init imagenet --minutes 849 --epochs 80 --batch-size 8 --lr 4e-3 --seed 0 \
  --val-images 40 --threads ${THREADS:-2} --input-size 448x352 --crop 320x256 --class-balance 0.5 --offset-balance 0.5 --resume "$@"
