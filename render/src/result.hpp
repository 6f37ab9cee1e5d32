#pragma once
// What the renderer reads from a result file: one snapshot ("frame") at a time, the run's
// conditions for titles, and the optional schema-v2 groups (force_chains, fabric, apr).

#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "h5read.hpp"

namespace mhdem::render {

inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct Chain { // one force-carrying contact drawn as a segment
  double xi = 0, yi = 0, xj = 0, yj = 0;
  double fn = 0; // compression +, tension -
  bool bonded = false;
  bool wall = false;
};

struct Grid { // cells row-major, ix fastest, row 0 at the bottom, over the wall box
  int nx = 0, ny = 0;
  std::vector<double> v;
  bool empty() const { return nx <= 0 || ny <= 0; }
};

struct Fabric {
  std::vector<double> counts;     // bins over [0, pi)
  std::array<double, 4> tensor{}; // F_xx, F_xy, F_yx, F_yy
  double anisotropy = 0;
  double direction = 0; // rad in [0, pi)
  double total() const;
};

struct Frame {
  int index = 0;
  std::string label, stage;
  double time = 0;
  std::int64_t step = 0;
  double axial_strain = kNaN, q = kNaN;
  // particles
  std::vector<std::int64_t> id;
  std::vector<double> x, y, r, vx, vy, omega;
  // contacts
  std::vector<std::int64_t> ci, cj;
  std::vector<double> fn, fs, cnx, cny;
  std::vector<int> bonded; // empty for files without contacts/bonded
  // walls: left, right, bottom, top
  std::array<double, 4> wall{};
  Grid pressure, porosity;                        // empty without a fluid grid
  std::optional<std::vector<Chain>> force_chains; // /force_chains when recorded
  std::map<std::string, Fabric> fabric;           // /fabric/{all,force,bonded} when recorded
  std::optional<Grid> apr_rate, apr_spin;         // /apr when recorded
  double width() const { return wall[1] - wall[0]; }
  double height() const { return wall[3] - wall[2]; }
  std::string group; // "/snapshots/<k>"
};

struct BondBreak {
  std::int64_t i = 0, j = 0;
  int type = 0; // 1 tension, 2 compression, 3 shear_rolling
  double x = 0, y = 0, time = 0;
};

class Result {
public:
  explicit Result(const std::string& path);
  const std::string& path() const { return h5_.path(); }
  const H5Reader& h5() const { return h5_; }
  int count() const { return static_cast<int>(labels_.size()); }
  const std::vector<std::string>& labels() const { return labels_; }

  // --at: a label (O, A, start, end:..., any label) or an index (0, -1 = last).
  int resolve(const std::string& at) const;
  Frame frame(int index) const;

  std::optional<double> summary(const std::string& key) const; // NaN values count as missing
  const std::string& config() const { return config_; }
  std::string scene_name() const;
  std::optional<double> config_number(const std::string& key) const; // first "key: number"
  double thickness() const; // L_z from /config, 1 if absent

  bool has_bond_breaks() const;
  std::vector<BondBreak> bond_breaks() const; // error naming /bond_breaks if absent

  // "T = 283 K, S_MH = 25 %, σ'_c = 1 MPa, q_cyc = 0.4 MPa" (parts that exist)
  std::string conditions() const;
  // "moment A (cyclic, t = 1.2 s, ε_a = 0.52 %, q = 0.40 MPa)"
  static std::string moment_text(const Frame& f);
  static std::string moment_details(const Frame& f); // "t = 1.2 s, eps_a = 0.52 %, q = 0.4 MPa"

private:
  H5Reader h5_;
  std::vector<std::string> labels_;
  std::map<std::string, double> summary_;
  std::string config_;
};

std::string format_number(double v, int significant = 3);
std::string format_stress(double pa); // "0.40 MPa" / "250 kPa"

} // namespace mhdem::render
