#!/bin/bash
# Round 3: the shipped round-2 run fine-tuned at 448x352 input (was 384x288): a warm restart,
# --lr 1.5e-3 on the one-cycle curve at 66% (about 4.4e-4), cosine to 3e-5 over the 110 more minutes (344 in all; 353 until step ~5830, shortened to end in this session).
export OMP_NUM_THREADS=${THREADS:-1} MKL_NUM_THREADS=${THREADS:-1} OMP_WAIT_POLICY=PASSIVE
. "$(dirname "$0")/../env.sh"  # cd $SEGWORK: the datasets of MODEL_CARD.md; this folder copied there as run_r3
smartx train-seg --data train_c --data train_d --data train_e --data train_f --val val_c \
  --out run_r3 --encoder lite0 --depth --init imagenet --minutes 344 --batch-size 8 --lr 1.5e-3 --seed 0 \
  --val-images 40 --threads ${THREADS:-1} --input-size 448x352 --resume "$@"
