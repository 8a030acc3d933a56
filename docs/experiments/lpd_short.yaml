# Short LPD diagnostic (docs/REPRODUCTION.md, experiment E1): the paper's LPD stage from its PD
# population, cut to 100 generations; the tournament cut to the last 20 elites on 20 terrains and
# the winner on 200 fresh terrains. Cells vary the learning-rate rule and the joint limits:
#   --set 'stages[0].strategy.alpha_mutation=additive'
#   --set trial.model.knee_limit.kp=3000 --set trial.model.knee_limit.kd=150 (etc., 10x Table 2)
seed: 1
threads: 1
trial:
  terrain: {preset: paper2d}
  time_cap: 60
stages:
  - name: lpd
    mask: lpd
    init: pd
    generations: 100
    torque_budget: 3000
    strategy: {sigma: 0.05}
    tournament: {elites: 20, terrains: 20, final_terrains: 200}
