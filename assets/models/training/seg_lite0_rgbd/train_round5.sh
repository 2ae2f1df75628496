#!/bin/bash
# Round 5: round 4's last checkpoint (step 9,867, 456 min) trained on at 448x352 with the
# class-balanced semantic loss (--class-balance 0.5: median-frequency weights, square root,
# capped at 3x) for the thin and rare classes; a warm restart, --lr 2e-3 on the one-cycle
# curve at 79% (about 3e-4), cosine to 4e-5 over 119 more minutes (575 in all).
export SMARTX_CACHE=/tmp/smartx_cache OMP_NUM_THREADS=${THREADS:-1} MKL_NUM_THREADS=${THREADS:-1} OMP_WAIT_POLICY=PASSIVE
cd /tmp/segwork   # the datasets of MODEL_CARD.md; this folder copied there as run_r5
/work/main/.venv/bin/smartx train-seg --data train_c --data train_d --data train_e --data train_f --val val_c \
  --out run_r5 --encoder lite0 --depth --init imagenet --minutes 575 --batch-size 8 --lr 2e-3 --seed 0 \
  --val-images 40 --threads ${THREADS:-1} --input-size 448x352 --class-balance 0.5 --resume "$@"
