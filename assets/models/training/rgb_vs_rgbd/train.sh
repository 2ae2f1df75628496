#!/bin/bash
# RGB against RGB-D at equal steps (issue #11, lever 1): the quick recipe's settings from
# the ImageNet weights, a step-based one-cycle schedule of 3 epochs (1,326 steps), one thread
# each, both at once on the 2 cores; only --depth differs.
export OMP_NUM_THREADS=1 MKL_NUM_THREADS=1 OMP_WAIT_POLICY=PASSIVE
. "$(dirname "$0")/../env.sh"  # $SEGWORK, smartx, SMARTX_CACHE
arm() {  # $1 = out folder, rest = extra flags
  out=$1; shift
  smartx train-seg --data train_c --data train_d --data train_e --data train_f --val val_c \
    --out $out --encoder lite0 --init imagenet --epochs 3 --batch-size 8 --lr 2e-3 --seed 0 \
    --val-images 40 --threads 1 --input-size 384x288 --crop 288x224 "$@" > $out.out 2>&1
}
rm -rf arm_rgb arm_rgbd
arm arm_rgb &
arm arm_rgbd --depth &
wait
