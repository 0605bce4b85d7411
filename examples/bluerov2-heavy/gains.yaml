# FSTSMC gains for the BlueROV2 Heavy (vehicle bluerov2-heavy), made by
#   uuvsmc tune --scenario bluerov2-helix --threads 1 --out examples/bluerov2-heavy/gains.yaml
# (objective tracking, margin 1e-3, m fixed at 3). Ipopt stopped at its 40-iteration limit
# (Maximum_Iterations_Exceeded: not converged); these are the best feasible point it evaluated, objective 3.068 at
# the projected start and 1.738 here, and every Theorem 2 condition holds for them (verify, controller scope, interval
# certificates). docs/vehicles.md "Gains" has the tracking numbers on the three bluerov2-* scenarios.
controller:
  type: fstsmc
  m: 3
  C: [0.7503718903987459, 0.8161417412888796, 0.4813150556226852, 0.5090806328045346, 1.3234154746201607, 14.427518214014144]
  K1: [0.9915533770809485, 1.5888011370104964, 1.7890448863909985, 0.15855713597412083, 0.16700209291238943, 3.115620927515054]
  K2: [0.022067290752028942, 0.010050941133933825, 0.016846421543222703, 0.10803978624639751, 0.1364874632384717, 0.04628396523677484]
  K3: [0.06133746730838981, 0.022194251004443142, 0.0655915448626509, 0.9358521698811041, 0.5223432844371195, 0.8106900538679683]
  K4: [0.2700312780297822, 0.5165230056813424, 0.45110099627339445, 1.0868918375967112, 0.7154267881327496, 1.0936303258839073]
  vf_dot_mode: filtered
  vf_dot_filter_time_constant: 0.05
