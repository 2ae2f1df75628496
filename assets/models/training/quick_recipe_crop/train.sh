#!/bin/bash
# The 60-minute quick recipe of MODEL_CARD.md on 288x224 windows of the 384x288 views.
. "$(dirname "$0")/../env.sh"  # $SEGWORK, smartx, SMARTX_CACHE
smartx train-seg --data train_c --data train_d --data train_e --data train_f --val val_c \
  --out run_quick_crop --encoder lite0 --depth --init imagenet --minutes 60 --batch-size 8 --lr 2e-3 --seed 0 \
  --val-images 40 --threads 2 --input-size 384x288 --crop 288x224 "$@"
