#!/bin/bash
# Round 14 (MODEL_CARD.md): round 9's last checkpoint trained on with round 9's recipe at --input-size
# 544x416, where round 9 itself scores higher on the thin classes without retraining (val_c AP50 0.781 ->
# 0.806). The 320x256 window is kept, so a step costs what round 9's did and the network sees the objects
# 1.2x larger. A warm restart with the clock set back 90 minutes (the curve restarts at 89 %, about 2e-4,
# cosine to 8e-5).   THREADS=1 ./train_round14.sh     (the same command again resumes it)
here=$(cd "$(dirname "$0")" && pwd)
SET_BACK=90 exec "$here/train_from_round9.sh" "${RUN:-run_r14}" --input-size 544x416 "$@"
