#!/bin/bash
# Round 6: round 5's last checkpoint (step 12,845, 570 minutes) trained on at 544x416, the
# input that round 5's network, unchanged, scored best at on val_c (AP50 0.772 against 0.749
# at 448x352; 0.753 at 512x384, 0.764 at 576x448), with round 5's class-balanced loss:
# a warm restart, --lr 2.5e-3 on the one-cycle curve at 82% (about 2.5e-4), cosine to
# 5e-5 over 122 more minutes (692 in all).
# --epochs 60: the default 30 would end the schedule after epoch 29, where round 5 stopped
# (a first start without it ran 60 steps at 5e-5 and was restarted from the same checkpoint).
# best_ap50 was set to -1 in the copied checkpoint so best.pt is chosen among this round's epochs.
export OMP_NUM_THREADS=${THREADS:-1} MKL_NUM_THREADS=${THREADS:-1} OMP_WAIT_POLICY=PASSIVE
. "$(dirname "$0")/../env.sh"  # cd $SEGWORK: the datasets of MODEL_CARD.md; this folder copied there as run_r6
smartx train-seg --data train_c --data train_d --data train_e --data train_f --val val_c \
  --out run_r6 --encoder lite0 --depth --init imagenet --minutes 692 --epochs 60 --batch-size 8 --lr 2.5e-3 --seed 0 \
  --val-images 40 --threads ${THREADS:-1} --input-size 544x416 --class-balance 0.5 --resume "$@"
