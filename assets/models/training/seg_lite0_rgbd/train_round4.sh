#!/bin/bash
# Round 4: round 3's last checkpoint (step 7,612) trained on at 448x352: a warm restart,
# --lr 2e-3 on the one-cycle curve at 73% (about 3.9e-4), cosine to 4e-5 over 126 more minutes (470 in all).
export OMP_NUM_THREADS=${THREADS:-1} MKL_NUM_THREADS=${THREADS:-1} OMP_WAIT_POLICY=PASSIVE
. "$(dirname "$0")/../env.sh"  # cd $SEGWORK: the datasets of MODEL_CARD.md; this folder copied there as run_r4
smartx train-seg --data train_c --data train_d --data train_e --data train_f --val val_c \
  --out run_r4 --encoder lite0 --depth --init imagenet --minutes 470 --batch-size 8 --lr 2e-3 --seed 0 \
  --val-images 40 --threads ${THREADS:-1} --input-size 448x352 --resume "$@"
