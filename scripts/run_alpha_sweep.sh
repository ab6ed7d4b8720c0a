#!/usr/bin/env bash
# The example sweep: the divergence order alpha of S2's Renyi reward in paper
# experiment A (the paper fixes alpha = 0.5), 200 realisations per point.
# Writes results/sweep_alpha/ (sweep.csv, the plot, a folder per point) and
# copies the plot to docs/img/sweep_alpha_rms.png.
set -euo pipefail
cd "$(dirname "$0")/.."
if [ -z "${BIN:-}" ]; then
  cmake --preset default > /dev/null && cmake --build --preset default -j2 > /dev/null
fi
bin=${BIN:-build/default/bin/infosched}
"$bin" sweep configs/paper/type_orientation.yaml \
  --set "policies[S2].reward.params.alpha=0.05,0.1,0.3,0.5,0.7,0.9,0.95" \
  --out results/sweep_alpha --metric rms_position_m | grep -v "realisations done"
mkdir -p docs/img docs/data
cp results/sweep_alpha/sweep_rms_position_m.png docs/img/sweep_alpha_rms.png
{ echo "S2's RMS against the Renyi order (\`./scripts/run_alpha_sweep.sh\`, 200 realisations per point)"; echo;
  echo "| alpha | RMS over [10, 60] s (m) | 95% interval (m) | GOSPA (m) | NEES |"; echo "|---|---|---|---|---|";
  awk -F, 'NR > 1 && $3 == "S2" { printf "| %s | %.2f | %.2f – %.2f | %.2f ± %.2f | %.2f |\n", $2, $5, $6, $7, $8, $9, $10 }' results/sweep_alpha/sweep.csv
} > docs/data/sweep_alpha.md
echo "table in docs/data/sweep_alpha.md, plot in docs/img/sweep_alpha_rms.png"
