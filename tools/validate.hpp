#pragma once
#include <cstdio>
#include <vector>

namespace mhdem::tools {
// Columns: reynolds,viscosity_Pa_s,time_s,velocity_dem_m_s,velocity_ode_m_s,terminal_ode_m_s
void write_settling(std::FILE* out, const std::vector<double>& reynolds);
// Rows of kind=degree (T_v, U DEM, U series) and kind=isochrone (T_v, z/H, u/u0 DEM, series),
// plus kind=param rows with the coefficients (M, k, c_v, u0).
void write_terzaghi(std::FILE* out, unsigned seed);
} // namespace mhdem::tools
