#include "export_vtk.hpp"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSignedCharArray.h>
#include <vtkTypeInt64Array.h>
#include <vtkXMLPolyDataWriter.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <unordered_map>

#include "analysis.hpp"

namespace mhdem::render {

namespace {

void write_vtp(vtkPolyData* pd, const std::string& path) {
  vtkNew<vtkXMLPolyDataWriter> w;
  w->SetFileName(path.c_str());
  w->SetInputData(pd);
  w->SetDataModeToAppended();
  w->EncodeAppendedDataOff();
  w->SetCompressorTypeToZLib();
  if (w->Write() != 1)
    throw RenderError(path + ": expected a writable .vtp file, got a write error");
}

vtkNew<vtkDoubleArray> array(const char* name, int comps) {
  vtkNew<vtkDoubleArray> a;
  a->SetName(name);
  a->SetNumberOfComponents(comps);
  return a;
}

void particles_vtp(const Frame& f, double thickness, const std::string& path) {
  const vtkIdType n = static_cast<vtkIdType>(f.id.size());
  vtkNew<vtkPoints> pts;
  pts->SetDataTypeToDouble();
  pts->SetNumberOfPoints(n);
  vtkNew<vtkCellArray> verts;
  auto radius = array("radius", 1), velocity = array("velocity", 3), spin = array("spin", 1),
       stress = array("stress", 9);
  vtkNew<vtkTypeInt64Array> id;
  id->SetName("id");
  auto s = particle_stress(f, thickness);
  for (vtkIdType p = 0; p < n; ++p) {
    size_t k = static_cast<size_t>(p);
    pts->SetPoint(p, f.x[k], f.y[k], 0.0);
    verts->InsertNextCell(1, &p);
    id->InsertNextValue(f.id[k]);
    radius->InsertNextValue(f.r[k]);
    double v[3] = {f.vx[k], f.vy[k], 0.0};
    velocity->InsertNextTuple(v);
    spin->InsertNextValue(f.omega[k]);
    double t[9] = {s[3 * k], s[3 * k + 2], 0, s[3 * k + 2], s[3 * k + 1], 0, 0, 0, 0};
    stress->InsertNextTuple(t);
  }
  vtkNew<vtkPolyData> pd;
  pd->SetPoints(pts);
  pd->SetVerts(verts);
  pd->GetPointData()->AddArray(id);
  pd->GetPointData()->AddArray(radius);
  pd->GetPointData()->SetScalars(radius);
  pd->GetPointData()->AddArray(velocity);
  pd->GetPointData()->SetVectors(velocity);
  pd->GetPointData()->AddArray(spin);
  pd->GetPointData()->AddArray(stress);
  write_vtp(pd, path);
}

void contacts_vtp(const Frame& f, const std::string& path) {
  std::unordered_map<std::int64_t, vtkIdType> idx;
  vtkNew<vtkPoints> pts;
  pts->SetDataTypeToDouble();
  for (size_t p = 0; p < f.id.size(); ++p) idx[f.id[p]] = pts->InsertNextPoint(f.x[p], f.y[p], 0.0);
  vtkNew<vtkCellArray> lines;
  auto fn = array("fn", 1), fs = array("fs", 1), normal = array("normal", 3);
  vtkNew<vtkSignedCharArray> bonded, wall;
  bonded->SetName("bonded");
  wall->SetName("wall");
  for (size_t c = 0; c < f.ci.size(); ++c) {
    auto a = idx.find(f.ci[c]);
    if (a == idx.end()) continue;
    vtkIdType ids[2] = {a->second, 0};
    if (f.cj[c] < 0) {
      double px, py, x = f.x[static_cast<size_t>(a->second)],
                     y = f.y[static_cast<size_t>(a->second)];
      wall_point(f.wall, static_cast<int>(-1 - f.cj[c]), x, y, px, py);
      ids[1] = pts->InsertNextPoint(px, py, 0.0);
    } else {
      auto b = idx.find(f.cj[c]);
      if (b == idx.end()) continue;
      ids[1] = b->second;
    }
    lines->InsertNextCell(2, ids);
    fn->InsertNextValue(f.fn[c]);
    fs->InsertNextValue(f.fs[c]);
    double nrm[3] = {f.cnx[c], f.cny[c], 0.0};
    normal->InsertNextTuple(nrm);
    bonded->InsertNextValue(static_cast<signed char>(!f.bonded.empty() && f.bonded[c] != 0));
    wall->InsertNextValue(static_cast<signed char>(f.cj[c] < 0 ? -1 - f.cj[c] + 1 : 0));
  }
  vtkNew<vtkPolyData> pd;
  pd->SetPoints(pts);
  pd->SetLines(lines);
  pd->GetCellData()->AddArray(fn);
  pd->GetCellData()->SetScalars(fn);
  pd->GetCellData()->AddArray(fs);
  pd->GetCellData()->AddArray(normal);
  pd->GetCellData()->AddArray(bonded);
  pd->GetCellData()->AddArray(wall);
  write_vtp(pd, path);
}

} // namespace

int export_vtk(const Result& res, const std::string& dir, bool quiet) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (!fs::is_directory(dir))
    throw RenderError(dir + ": expected a directory for the .vtp files, got one that cannot be "
                            "created");
  const int n = res.count();
  if (n == 0) res.h5().fail("/snapshots", "at least one snapshot", "none (@count = 0)");
  std::vector<double> times;
  std::vector<std::string> labels;
  const double thickness = res.thickness();
  for (int k = 0; k < n; ++k) {
    Frame f = res.frame(k);
    std::string sk = std::to_string(k);
    particles_vtp(f, thickness, (fs::path(dir) / ("particles_" + sk + ".vtp")).string());
    contacts_vtp(f, (fs::path(dir) / ("contacts_" + sk + ".vtp")).string());
    times.push_back(f.time);
    labels.push_back(f.label);
  }
  bool increasing = true;
  for (size_t k = 1; k < times.size(); ++k) increasing = increasing && times[k] > times[k - 1];
  std::string stem = fs::path(res.path()).stem().string();
  fs::path pvd = fs::path(dir) / (stem + ".pvd");
  std::ofstream out(pvd);
  out << "<?xml version=\"1.0\"?>\n"
      << "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
      << "  <Collection>\n";
  for (int k = 0; k < n; ++k) {
    char t[64];
    std::snprintf(t, sizeof t, "%.17g", increasing ? times[static_cast<size_t>(k)] : double(k));
    out << "    <DataSet timestep=\"" << t
        << "\" group=\"\" part=\"0\" name=\"particles\" file=\"particles_" << k << ".vtp\"/>\n";
    out << "    <DataSet timestep=\"" << t
        << "\" group=\"\" part=\"1\" name=\"contacts\" file=\"contacts_" << k << ".vtp\"/>\n";
  }
  out << "  </Collection>\n</VTKFile>\n";
  out.close();
  if (!out) throw RenderError(pvd.string() + ": expected a writable .pvd file, got a write error");
  if (!quiet)
    std::fprintf(stderr, "mhdem-render export-vtk: %d snapshots (timestep = %s)\n", n,
                 increasing ? "snapshot time [s]" : "snapshot index: times not increasing");
  return 0;
}

} // namespace mhdem::render
