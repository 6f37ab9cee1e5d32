# Pure sand (physics.md §7.4): drained monotonic q_f,sand at every confining pressure the MHBS
# series use (q_cyc,sand = 5/6 q_f,sand), and the undrained cyclic liquefaction test (Fig. 9).
series: sand
title: Pure sand (no bonds)
monotonic_sigma_c_MPa: [0.1, 1, 2, 3]
cyclic_sigma_c_MPa: [1]
