#!/bin/bash
# Round 5: round 4's last checkpoint (step 9,867, 456 minutes) trained on at 448x352 with a
# class-balanced semantic loss (--class-balance 0.5): a warm restart, --lr 2.5e-3 on the
# one-cycle curve at 79% (about 3.4e-4), cosine to 5e-5 over 124 more minutes (580 in all); after
# 45 steps it was stopped and resumed with --minutes 570 (lr 3.0e-4 there) so it ends within the session.
# best_ap50 was set to -1 in the copied checkpoint so best.pt is chosen among this round's epochs.
export OMP_NUM_THREADS=${THREADS:-1} MKL_NUM_THREADS=${THREADS:-1} OMP_WAIT_POLICY=PASSIVE
. "$(dirname "$0")/../env.sh"  # cd $SEGWORK: the datasets of MODEL_CARD.md; this folder copied there as run_r5
smartx train-seg --data train_c --data train_d --data train_e --data train_f --val val_c \
  --out run_r5 --encoder lite0 --depth --init imagenet --minutes 570 --batch-size 8 --lr 2.5e-3 --seed 0 \
  --val-images 40 --threads ${THREADS:-1} --input-size 448x352 --class-balance 0.5 --resume "$@"
