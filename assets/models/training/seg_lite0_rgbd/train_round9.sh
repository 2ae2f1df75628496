#!/bin/bash
# Round 9: round 8's last checkpoint (step 18,219; round 7's run trained on 1,829 more steps, not shipped)
# trained on with per-instance offset weights (--offset-balance 0.5): on val_c a spoon's votes reach its
# centre for 39 % of its pixels against 80-90 % for compact objects, and per-pixel offset loss lets a
# plate outvote it 25 to 1. Otherwise round 7's recipe; a warm restart at 88 % of an 849-minute curve
# (--lr 4e-3 there is about 2.2e-4), cosine to 8e-5 over about 100 minutes. best_ap50 was set to -1 in
# the copied checkpoint so best.pt is chosen among this round's epochs.
export OMP_NUM_THREADS=${THREADS:-2} MKL_NUM_THREADS=${THREADS:-2} OMP_WAIT_POLICY=PASSIVE
. "$(dirname "$0")/../env.sh"  # cd $SEGWORK: the datasets of MODEL_CARD.md; run_r9 holds the copied checkpoint
smartx train-seg --data train_c --data train_d --data train_e --data train_f --val val_c \
  --out run_r9 --encoder lite0 --depth --init imagenet --minutes 849 --epochs 80 --batch-size 8 --lr 4e-3 --seed 0 \
  --val-images 40 --threads ${THREADS:-2} --input-size 448x352 --crop 320x256 --class-balance 0.5 --offset-balance 0.5 --resume "$@"
