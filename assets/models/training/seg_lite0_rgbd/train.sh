#!/bin/bash
export OMP_NUM_THREADS=2 MKL_NUM_THREADS=2
. "$(dirname "$0")/../env.sh"  # $SEGWORK, smartx, SMARTX_CACHE
smartx train-seg --data train_c --data train_d --data train_e --data train_f --val val_c \
  --out run_lite --encoder lite0 --depth --init imagenet --minutes 135 --batch-size 8 --lr 2e-3 --seed 0 \
  --val-images 40 --threads 2 "$@"
