# Series T02 (physics.md §7.4): effect of the MH temperature.
series: T02
title: Effect of temperature
vary: T_K
figures: [fig16_temperature, fig17_bond_rates_temperature]
T_K: [268, 274, 283]
S_MH: [0.25]
sigma_c_MPa: [1]
