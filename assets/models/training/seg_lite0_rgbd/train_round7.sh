#!/bin/bash
# Round 7: round 5's last checkpoint (step 12,845, 570 minutes; commit 0aadd5d) trained on at
# 448x352 on random 320x256 windows of the views (--crop, the lever that made the quick recipe
# reach in 60 minutes what round 5 needed 570 for), with round 5's class-balanced loss: a warm
# restart, --lr 4e-3 on the one-cycle curve at 84% (about 3.5e-4), cosine to 8e-5 over 110 more
# minutes (680 in all). --epochs 60: the default 30 would end the schedule where round 5 stopped.
# best_ap50 was set to -1 in the copied checkpoint so best.pt is chosen among this round's epochs.
export OMP_NUM_THREADS=${THREADS:-2} MKL_NUM_THREADS=${THREADS:-2} OMP_WAIT_POLICY=PASSIVE
. "$(dirname "$0")/../env.sh"  # cd $SEGWORK: the datasets of MODEL_CARD.md; this folder copied there as run_r7
smartx train-seg --data train_c --data train_d --data train_e --data train_f --val val_c \
  --out run_r7 --encoder lite0 --depth --init imagenet --minutes 680 --epochs 60 --batch-size 8 --lr 4e-3 --seed 0 \
  --val-images 40 --threads ${THREADS:-2} --input-size 448x352 --crop 320x256 --class-balance 0.5 --resume "$@"
