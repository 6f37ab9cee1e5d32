#pragma once
// ParaView export: per snapshot k, DIR/particles_<k>.vtp (vertices with id, radius, velocity,
// spin, stress) and DIR/contacts_<k>.vtp (lines between centres, or centre to wall point, with
// fn, fs, normal, bonded, wall), and DIR/<run>.pvd listing both as parts of a time series.

#include <string>

#include "result.hpp"

namespace mhdem::render {

int export_vtk(const Result& res, const std::string& dir, bool quiet);

} // namespace mhdem::render
