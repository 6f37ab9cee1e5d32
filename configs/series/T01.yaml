# Series T01 (physics.md §7.4, paper Table 2 + Fig. 20): effect of the confining pressure.
series: T01
title: Effect of the effective confining pressure
vary: sigma_c_MPa
figures: [fig20_confining, fig21_bond_rates_confining]
T_K: [283]
S_MH: [0.25]
sigma_c_MPa: [0.1, 1, 2, 3]
