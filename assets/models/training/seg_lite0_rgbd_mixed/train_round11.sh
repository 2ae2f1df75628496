#!/bin/bash
# Round 11 (not shipped; its resumable run is this folder): round 9's last checkpoint (19,834 steps) trained on with MuJoCo's renders beside pybullet's:
# round 9 scores AP50 0.711 on a MuJoCo-rendered validation set against 0.781 on val_c, and the fused
# no-push F1 on Table I made on MuJoCo is 2 points under pybullet's. train_m, train_m2, train_m3 are
# `smartx make-dataset --scenes 80 --renders-per-scene 3 --backend mujoco` with seeds 1011-1013.
# Otherwise round 9's recipe and warm restart: the copied checkpoint's clock was set back 80 minutes
# and best_ap50 to -1, so best.pt is chosen among this round's epochs.
export OMP_NUM_THREADS=${THREADS:-2} MKL_NUM_THREADS=${THREADS:-2} OMP_WAIT_POLICY=PASSIVE
. "$(dirname "$0")/../env.sh"  # cd $SEGWORK: the datasets of MODEL_CARD.md; run_r11 holds a copy of this folder (or of round 9's run, clock set back)
smartx train-seg --data train_c --data train_d --data train_e --data train_f \
  --data train_m --data train_m2 --data train_m3 --val val_c \
  --out run_r11 --encoder lite0 --depth --init imagenet --minutes 849 --epochs 80 --batch-size 8 --lr 4e-3 --seed 0 \
  --val-images 40 --threads ${THREADS:-2} --input-size 448x352 --crop 320x256 --class-balance 0.5 --offset-balance 0.5 --resume "$@"
