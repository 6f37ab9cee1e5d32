# Series T03 (physics.md §7.4): effect of the MH saturation.
series: T03
title: Effect of MH saturation
vary: S_MH
figures: [fig18_saturation, fig19_bond_rates_saturation]
T_K: [283]
S_MH: [0.25, 0.30, 0.40, 0.50]
sigma_c_MPa: [1]
