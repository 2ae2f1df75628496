#!/bin/bash
# The light stride-2 tail (`--head light`) distilled from the shipped round-9 network (MODEL_CARD.md,
# "A lighter tail"): the student copies segmenter.pt below stride 2 (frozen) and trains its depthwise-
# separable last decoder level and heads on the teacher's outputs plus half the usual label losses.
#   ./train_light.sh run_light          # the same command again resumes the run
set -e
run=${1:?usage: train_light.sh RUN [train-seg options]}; shift
here=$(cd "$(dirname "$0")" && pwd)
export OMP_NUM_THREADS=${THREADS:-2} MKL_NUM_THREADS=${THREADS:-2} OMP_WAIT_POLICY=PASSIVE
. "$(dirname "$0")/../env.sh"  # $SEGWORK, smartx, SMARTX_CACHE
resume=(); [ -e "$SEGWORK/$run/checkpoint.pt" ] && resume=(--resume)
# the datasets of MODEL_CARD.md
smartx train-seg --data train_c --data train_d --data train_e --data train_f --val val_c \
  --out "$run" --encoder lite0 --depth --head light --teacher "$here/../../segmenter.pt" --epochs 6 --batch-size 8 \
  --lr 2e-3 --seed 0 --val-images 40 --threads ${THREADS:-2} --input-size 448x352 --crop 320x256 --offset-balance 0.5 "${resume[@]}" "$@"
