#!/bin/bash
# Round 2: a warm restart of the finished 135-minute run, peak lr 1e-3, cosine over a 233-minute total budget (was 265; shortened at step 3412).
export OMP_NUM_THREADS=2 MKL_NUM_THREADS=2 OMP_WAIT_POLICY=PASSIVE
. "$(dirname "$0")/../env.sh"  # $SEGWORK, smartx, SMARTX_CACHE
smartx train-seg --data train_c --data train_d --data train_e --data train_f --val val_c \
  --out run_lite --encoder lite0 --depth --init imagenet --minutes 233 --batch-size 8 --lr 1e-3 --seed 0 \
  --val-images 40 --threads 2 --resume "$@"
