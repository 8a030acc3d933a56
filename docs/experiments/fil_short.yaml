# Short FIL diagnostic (docs/REPRODUCTION.md, experiment E2): the paper's FIL stage bootstrapped on
# the LPD winner of our 500-generation paper run, cut to 150 generations; tournament of the last 20
# elites on 20 terrains, the winner on 200 fresh terrains. Cells vary the learning rates:
#   --set 'stages[0].bootstrap_learning_rate=1' --set 'stages[0].strategy.alpha_mutation=additive'
seed: 1
threads: 1
trial:
  terrain: {preset: paper2d}
  time_cap: 120
stages:
  - name: fil
    mask: fil
    init: bootstrap
    bootstrap_from: docs/results/paper_lpd_winner_seed1.yaml   # run from the project root
    bootstrap_sigma: 0.05
    generations: 150
    torque_budget: 1000
    strategy: {sigma: 0.005}
    tournament: {elites: 20, terrains: 20, final_terrains: 200}
