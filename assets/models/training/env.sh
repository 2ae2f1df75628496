# Sourced by the recipes here (". "$(dirname "$0")/../env.sh""): the datasets' folder, smartx from
# PATH, and a cache beside the datasets unless SMARTX_CACHE is set. Leaves the shell in $SEGWORK.
: "${SEGWORK:?set SEGWORK to the folder holding the datasets of MODEL_CARD.md (train_c ... val_c)}"
command -v smartx >/dev/null || { echo "smartx is not on PATH: activate the virtual environment it is installed in" >&2; exit 2; }
export SMARTX_CACHE="${SMARTX_CACHE:-$SEGWORK/.smartx_cache}"
cd "$SEGWORK"
