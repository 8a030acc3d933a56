# The reduced (RSIL) mask from lrwalk's own pruned runs (session 11; docs/RESULTS.md "Pruning and
# Table 3"): connections that survived pruning in >= 80 % of 4 runs, plus the local links and biases:
#   lrwalk rsil-mask docs/results/e14_prune/first_parent docs/results/e14_prune/first_parent_seed2 \
#     docs/results/paper2d/seed3 docs/results/paper2d_both/seed4 -o configs/masks/lrwalk_rsil.yaml
# 14 of the 78 non-local connections (the paper's configs/masks/paper_rsil.yaml: 15 of 78, from 50 runs).
model: 2d
networks: [upper_body, inter_leg, stance_knee, swing_knee, stance_ankle, swing_ankle]
mask:
  phi_b:     [1, 0, 0, 0, 0, 0]
  phi_t_st:  [0, 1, 0, 0, 0, 0]
  phi_il:    [0, 1, 0, 0, 0, 0]
  phi_k_st:  [1, 1, 1, 1, 0, 0]
  phi_k_sw:  [1, 0, 0, 1, 1, 0]
  phi_a_st:  [0, 0, 0, 0, 1, 0]
  phi_a_sw:  [0, 1, 0, 0, 1, 1]
  dphi_b:    [1, 1, 0, 0, 0, 0]
  dphi_t_st: [0, 0, 0, 1, 0, 1]
  dphi_il:   [0, 1, 0, 1, 0, 0]
  dphi_k_st: [0, 0, 1, 0, 0, 0]
  dphi_k_sw: [0, 0, 0, 1, 0, 0]
  dphi_a_st: [0, 0, 0, 0, 1, 0]
  dphi_a_sw: [0, 0, 0, 0, 0, 1]
  DS:        [0, 0, 0, 0, 1, 1]
  bias:      [1, 1, 1, 1, 1, 1]
