// See dataset.hpp. Layout as Capytaine's `separate_complex_values` output, so
// xarray.open_dataset + capytaine's merge_complex_values give complex arrays back.
#include "io/dataset.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

#include <netcdf.h>

#include "core/error.hpp"
#include "io/netcdf_file.hpp"

namespace abreast::io {
namespace {

// Row-major (omega, i, j) block of real matrices, stored as [omega][radiating j][influenced i]
// following Capytaine's added_mass(omega, radiating_dof, influenced_dof).
std::vector<double> radiation_block(const std::vector<Eigen::MatrixXd>& per_omega) {
  std::vector<double> v;
  for (const auto& m : per_omega)
    for (int j = 0; j < m.cols(); ++j)
      for (int i = 0; i < m.rows(); ++i) v.push_back(m(i, j));
  return v;
}

// (complex, omega, heading, column) from per-omega (heading × column) complex matrices.
std::vector<double> complex_block(const std::vector<Eigen::MatrixXcd>& per_omega) {
  std::vector<double> v;
  for (int part = 0; part < 2; ++part)
    for (const auto& m : per_omega)
      for (int h = 0; h < m.rows(); ++h)
        for (int c = 0; c < m.cols(); ++c) v.push_back(part == 0 ? m(h, c).real() : m(h, c).imag());
  return v;
}

// (omega, heading, column) from per-omega (heading × column) real matrices.
std::vector<double> real_block(const std::vector<Eigen::MatrixXd>& per_omega) {
  std::vector<double> v;
  for (const auto& m : per_omega)
    for (int h = 0; h < m.rows(); ++h)
      for (int c = 0; c < m.cols(); ++c) v.push_back(m(h, c));
  return v;
}

std::vector<double> matrix_rows(const Eigen::MatrixXd& m) {
  std::vector<double> v;
  for (int i = 0; i < m.rows(); ++i)
    for (int j = 0; j < m.cols(); ++j) v.push_back(m(i, j));
  return v;
}

}  // namespace

void write_netcdf(const Dataset& d, const std::filesystem::path& path) {
  const std::size_t nw = d.omegas.size(), nh = d.headings.size(), n = d.dof_names.size();
  NetcdfFile::write(path, [&](NetcdfFile& f) {
    const int dw = f.define_dimension("omega", nw);
    const int dh = f.define_dimension("wave_direction", nh);
    const int dr = f.define_dimension("radiating_dof", n);
    const int di = f.define_dimension("influenced_dof", n);
    const int dc = f.define_dimension("complex", 2);
    const int db = f.define_dimension("body", d.body_names.size());
    const int dx = f.define_dimension("xyz", 3);

    const int v_omega = f.define_double("omega", {dw});
    f.put_attribute(v_omega, "units", "rad/s");
    f.put_attribute(v_omega, "long_name", "Angular frequency");
    const int v_period = f.define_double("period", {dw});
    f.put_attribute(v_period, "units", "s");
    const int v_k = f.define_double("wavenumber", {dw});
    f.put_attribute(v_k, "units", "rad/m");
    const int v_dir = f.define_double("wave_direction", {dh});
    f.put_attribute(v_dir, "units", "rad");
    f.put_attribute(v_dir, "long_name", "Direction of propagation, from +x towards +y");
    const int v_rdof = f.define_string("radiating_dof", {dr});
    const int v_idof = f.define_string("influenced_dof", {di});
    const int v_complex = f.define_string("complex", {dc});
    const int v_body = f.define_string("body", {db});
    const int v_pos = f.define_double("body_position", {db, dx});
    f.put_attribute(v_pos, "units", "m");
    const int v_cog = f.define_double("body_center_of_gravity", {db, dx});
    f.put_attribute(v_cog, "units", "m");
    f.put_attribute(v_cog, "frame", "body");

    const int v_A = f.define_double("added_mass", {dw, dr, di});
    f.put_attribute(v_A, "long_name", "Added mass");
    f.put_attribute(v_A, "units", "kg, kg.m or kg.m^2");
    const int v_B = f.define_double("radiation_damping", {dw, dr, di});
    f.put_attribute(v_B, "long_name", "Radiation damping");
    f.put_attribute(v_B, "units", "kg/s, kg.m/s or kg.m^2/s");
    const int v_F = f.define_double("excitation_force", {dc, dw, dh, di});
    f.put_attribute(v_F, "long_name", "Excitation force per unit wave amplitude (Froude-Krylov + diffraction)");
    const int v_FK = f.define_double("Froude_Krylov_force", {dc, dw, dh, di});
    const int v_FD = f.define_double("diffraction_force", {dc, dw, dh, di});
    for (int v : {v_F, v_FK, v_FD}) f.put_attribute(v, "units", "N/m or N.m/m");
    const int v_C = f.define_double("hydrostatic_stiffness", {di, dr});
    f.put_attribute(v_C, "long_name", "Hydrostatic restoring matrix about each body's centre of gravity");
    const int v_M = f.define_double("inertia_matrix", {di, dr});
    f.put_attribute(v_M, "long_name", "Rigid-body inertia matrix about each body's centre of gravity");

    int v_rao = -1, v_eta = -1, v_px = -1, v_py = -1;
    if (!d.rao.empty()) {
      v_rao = f.define_double("RAO", {dc, dw, dh, dr});
      f.put_attribute(v_rao, "long_name", "Motion per unit wave amplitude");
      f.put_attribute(v_rao, "units", "m/m or rad/m");
    }
    if (!d.points.empty()) {
      const int dp = f.define_dimension("point", d.points.size());
      v_px = f.define_double("point_x", {dp});
      v_py = f.define_double("point_y", {dp});
      f.put_attribute(v_px, "units", "m");
      f.put_attribute(v_py, "units", "m");
      if (!d.free_surface_elevation.empty()) {
        v_eta = f.define_double("free_surface_elevation", {dc, dw, dh, dp});
        f.put_attribute(v_eta, "long_name", "Total free-surface elevation per unit wave amplitude");
        f.put_attribute(v_eta, "units", "m/m");
      }
    }
    int v_gx = -1, v_gy = -1, v_grid = -1;
    if (!d.grid_x.empty()) {
      const int dgx = f.define_dimension("grid_x", d.grid_x.size());
      const int dgy = f.define_dimension("grid_y", d.grid_y.size());
      v_gx = f.define_double("grid_x", {dgx});
      v_gy = f.define_double("grid_y", {dgy});
      f.put_attribute(v_gx, "units", "m");
      f.put_attribute(v_gy, "units", "m");
      v_grid = f.define_double("free_surface_grid_elevation", {dc, dh, dgy, dgx});
      f.put_attribute(v_grid, "long_name", "Total free-surface elevation per unit wave amplitude on a grid (NaN inside hulls)");
      f.put_attribute(v_grid, "units", "m/m");
      f.put_attribute(v_grid, "omega", d.grid_omega);
    }
    int v_drift = -1, v_drift_far = -1, v_far_dof = -1;
    if (!d.drift_force.empty()) {
      v_drift = f.define_double("drift_force", {dw, dh, di});
      f.put_attribute(v_drift, "long_name",
                      "Mean drift force per unit wave amplitude squared, per body about its centre of gravity");
      f.put_attribute(v_drift, "units", "N/m^2 or N.m/m^2");
      f.put_attribute(v_drift, "method", d.drift_method);
      const int dfar = f.define_dimension("far_field_dof", 3);
      v_far_dof = f.define_string("far_field_dof", {dfar});
      v_drift_far = f.define_double("drift_force_far_field", {dw, dh, dfar});
      f.put_attribute(v_drift_far, "long_name",
                      "Mean drift force on all bodies together from the Kochin function (Maruo/Newman), yaw about the origin");
      f.put_attribute(v_drift_far, "units", "N/m^2 or N.m/m^2");
    }
    const int v_rho = f.define_double("rho", {});
    const int v_g = f.define_double("g", {});
    const int v_h = f.define_double("water_depth", {});

    const int G = NetcdfFile::kGlobal;
    f.put_attribute(G, "title", "abreast frequency-domain results");
    f.put_attribute(G, "time_convention", "exp(-i*omega*t)");
    f.put_attribute(G, "abreast_version", ABREAST_VERSION);
    f.put_attribute(G, "n_panels", d.n_panels);
    f.put_attribute(G, "formulation", d.formulation);
    f.put_attribute(G, "precision", d.precision);
    f.put_attribute(G, "case_file", d.case_file);
    f.put_attribute(G, "case", d.case_text);
    f.put_attribute(G, "mesh_statistics", d.mesh_statistics);
    std::string warnings;
    for (const auto& w : d.warnings) warnings += w + "\n";
    f.put_attribute(G, "warnings", warnings);
    f.put_attribute(G, "n_warnings", static_cast<int>(d.warnings.size()));
    if (!d.summary.empty()) {
      f.put_attribute(G, "summary", d.summary);
      f.put_attribute(G, "termination", d.termination);
      f.put_attribute(G, "symmetry_used", d.symmetry_used);
      f.put_attribute(G, "lids", d.lids);
      f.put_attribute(G, "wall_time_s", d.wall_time_s);
    }
    if (!d.inputs_digest.empty()) f.put_attribute(G, "inputs_digest", d.inputs_digest);
    for (std::size_t b = 0; b < d.body_names.size(); ++b) {
      const auto& p = d.body_positions[b];
      const auto& c = d.body_centers_of_gravity[b];
      f.put_attribute(G, d.body_names[b] + "__position", std::vector<double>{p.x(), p.y(), p.z()});
      f.put_attribute(G, d.body_names[b] + "__center_of_gravity", std::vector<double>{c.x(), c.y(), c.z()});
      if (b < d.body_loading.size() && !d.body_loading[b].empty()) {
        f.put_attribute(G, d.body_names[b] + "__loading", d.body_loading[b]);
        f.put_attribute(G, d.body_names[b] + "__loading_draft", d.body_loading_draft[b]);
      }
    }

    f.put(v_omega, d.omegas);
    std::vector<double> period, k;
    for (std::size_t i = 0; i < nw; ++i) {
      period.push_back(d.omegas[i] > 0 ? 2 * M_PI / d.omegas[i] : std::numeric_limits<double>::infinity());
      k.push_back(i < d.wave_numbers.size() ? d.wave_numbers[i] : NAN);
    }
    f.put(v_period, period);
    f.put(v_k, k);
    f.put(v_dir, d.headings);
    f.put(v_rdof, d.dof_names);
    f.put(v_idof, d.dof_names);
    f.put(v_complex, std::vector<std::string>{"re", "im"});
    f.put(v_body, d.body_names);
    std::vector<double> pos, cog;
    for (std::size_t b = 0; b < d.body_names.size(); ++b)
      for (int a = 0; a < 3; ++a) {
        pos.push_back(d.body_positions[b][a]);
        cog.push_back(d.body_centers_of_gravity[b][a]);
      }
    f.put(v_pos, pos);
    f.put(v_cog, cog);
    f.put(v_A, radiation_block(d.added_mass));
    f.put(v_B, radiation_block(d.radiation_damping));
    std::vector<Eigen::MatrixXcd> total;
    for (std::size_t i = 0; i < nw; ++i) total.push_back(d.froude_krylov[i] + d.diffraction[i]);
    f.put(v_F, complex_block(total));
    f.put(v_FK, complex_block(d.froude_krylov));
    f.put(v_FD, complex_block(d.diffraction));
    f.put(v_C, matrix_rows(d.hydrostatic_stiffness));
    f.put(v_M, matrix_rows(d.inertia_matrix));
    if (v_rao >= 0) f.put(v_rao, complex_block(d.rao));
    if (v_px >= 0) {
      std::vector<double> px, py;
      for (const auto& p : d.points) {
        px.push_back(p.x());
        py.push_back(p.y());
      }
      f.put(v_px, px);
      f.put(v_py, py);
    }
    if (v_eta >= 0) f.put(v_eta, complex_block(d.free_surface_elevation));
    if (v_grid >= 0) {
      f.put(v_gx, d.grid_x);
      f.put(v_gy, d.grid_y);
      f.put(v_grid, complex_block({d.free_surface_grid_elevation}));
    }
    if (v_drift >= 0) {
      f.put(v_drift, real_block(d.drift_force));
      f.put(v_far_dof, std::vector<std::string>{"Surge", "Sway", "Yaw"});
      f.put(v_drift_far, real_block(d.drift_force_far_field));
    }
    f.put(v_rho, std::vector<double>{d.rho});
    f.put(v_g, std::vector<double>{d.g});
    f.put(v_h, std::vector<double>{d.water_depth});
  });
}

// ---------------------------------------------------------------------------------------
// Reading back (for `abreast stats`, `abreast plot` and the tests).
namespace {

struct Reader {
  int id = -1;
  std::string file;
  ~Reader() {
    if (id >= 0) nc_close(id);
  }
  [[noreturn]] void fail(const std::string& what, const std::string& expected) const {
    throw InputError(file, what, expected);
  }
  bool has(const std::string& name) const {
    int v;
    return nc_inq_varid(id, name.c_str(), &v) == NC_NOERR;
  }
  int var(const std::string& name) const {
    int v;
    if (nc_inq_varid(id, name.c_str(), &v) != NC_NOERR) {
      fail("no variable '" + name + "'", "an abreast or Capytaine results file");
    }
    return v;
  }
  std::size_t dim(const std::string& name) const {
    int d;
    std::size_t len = 0;
    if (nc_inq_dimid(id, name.c_str(), &d) != NC_NOERR || nc_inq_dimlen(id, d, &len) != NC_NOERR) {
      fail("no dimension '" + name + "'", "an abreast results file");
    }
    return len;
  }
  std::vector<double> doubles(const std::string& name, std::size_t expected) const {
    const int v = var(name);
    int ndims = 0;
    nc_inq_varndims(id, v, &ndims);
    std::vector<int> dims(static_cast<std::size_t>(ndims));
    nc_inq_vardimid(id, v, dims.data());
    std::size_t total = 1;
    for (int d : dims) {
      std::size_t len;
      nc_inq_dimlen(id, d, &len);
      total *= len;
    }
    if (total != expected) {
      fail("variable '" + name + "' has " + std::to_string(total) + " values",
           std::to_string(expected) + " values");
    }
    std::vector<double> out(total);
    if (total > 0 && nc_get_var_double(id, v, out.data()) != NC_NOERR) fail("cannot read '" + name + "'", "readable data");
    return out;
  }
  std::vector<std::string> strings(const std::string& name, std::size_t expected) const {
    const int v = var(name);
    std::vector<char*> raw(expected, nullptr);
    if (expected > 0 && nc_get_var_string(id, v, raw.data()) != NC_NOERR) {
      fail("cannot read strings '" + name + "'", "a NetCDF-4 string variable");
    }
    std::vector<std::string> out;
    for (char* s : raw) out.emplace_back(s ? s : "");
    if (expected > 0) nc_free_string(expected, raw.data());
    return out;
  }
  std::string text_attribute(const std::string& name) const {
    std::size_t len = 0;
    if (nc_inq_attlen(id, NC_GLOBAL, name.c_str(), &len) != NC_NOERR) return {};
    std::string s(len, '\0');
    nc_get_att_text(id, NC_GLOBAL, name.c_str(), s.data());
    return s;
  }
};

std::vector<Eigen::MatrixXd> unpack_radiation(const std::vector<double>& v, std::size_t nw, std::size_t n) {
  std::vector<Eigen::MatrixXd> out;
  std::size_t k = 0;
  for (std::size_t w = 0; w < nw; ++w) {
    Eigen::MatrixXd m(n, n);
    for (std::size_t j = 0; j < n; ++j)
      for (std::size_t i = 0; i < n; ++i) m(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = v[k++];
    out.push_back(m);
  }
  return out;
}

std::vector<Eigen::MatrixXcd> unpack_complex(const std::vector<double>& v, std::size_t nw, std::size_t nh,
                                             std::size_t nc) {
  std::vector<Eigen::MatrixXcd> out(nw, Eigen::MatrixXcd(nh, nc));
  const std::size_t half = nw * nh * nc;
  for (std::size_t w = 0; w < nw; ++w)
    for (std::size_t h = 0; h < nh; ++h)
      for (std::size_t c = 0; c < nc; ++c) {
        const std::size_t k = (w * nh + h) * nc + c;
        out[w](static_cast<Eigen::Index>(h), static_cast<Eigen::Index>(c)) = {v[k], v[half + k]};
      }
  return out;
}

std::vector<Eigen::MatrixXd> unpack_real(const std::vector<double>& v, std::size_t nw, std::size_t nh, std::size_t nc) {
  std::vector<Eigen::MatrixXd> out(nw, Eigen::MatrixXd(nh, nc));
  for (std::size_t w = 0; w < nw; ++w)
    for (std::size_t h = 0; h < nh; ++h)
      for (std::size_t c = 0; c < nc; ++c)
        out[w](static_cast<Eigen::Index>(h), static_cast<Eigen::Index>(c)) = v[(w * nh + h) * nc + c];
  return out;
}

}  // namespace

Dataset read_netcdf(const std::filesystem::path& path) {
  Reader r;
  r.file = path.string();
  if (nc_open(r.file.c_str(), NC_NOWRITE, &r.id) != NC_NOERR) {
    r.id = -1;
    r.fail("cannot open as NetCDF", "a results file written by abreast solve");
  }
  Dataset d;
  const std::size_t nw = r.dim("omega"), nh = r.dim("wave_direction"), n = r.dim("influenced_dof");
  const std::size_t nb = r.dim("body");
  d.omegas = r.doubles("omega", nw);
  d.headings = r.doubles("wave_direction", nh);
  if (r.has("wavenumber")) d.wave_numbers = r.doubles("wavenumber", nw);
  d.dof_names = r.strings("influenced_dof", n);
  d.body_names = r.strings("body", nb);
  const auto pos = r.doubles("body_position", nb * 3), cog = r.doubles("body_center_of_gravity", nb * 3);
  for (std::size_t b = 0; b < nb; ++b) {
    d.body_positions.emplace_back(pos[3 * b], pos[3 * b + 1], pos[3 * b + 2]);
    d.body_centers_of_gravity.emplace_back(cog[3 * b], cog[3 * b + 1], cog[3 * b + 2]);
  }
  d.added_mass = unpack_radiation(r.doubles("added_mass", nw * n * n), nw, n);
  d.radiation_damping = unpack_radiation(r.doubles("radiation_damping", nw * n * n), nw, n);
  d.froude_krylov = unpack_complex(r.doubles("Froude_Krylov_force", 2 * nw * nh * n), nw, nh, n);
  d.diffraction = unpack_complex(r.doubles("diffraction_force", 2 * nw * nh * n), nw, nh, n);
  const auto C = r.doubles("hydrostatic_stiffness", n * n), M = r.doubles("inertia_matrix", n * n);
  d.hydrostatic_stiffness = Eigen::Map<const Eigen::Matrix<double, -1, -1, Eigen::RowMajor>>(
      C.data(), static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(n));
  d.inertia_matrix = Eigen::Map<const Eigen::Matrix<double, -1, -1, Eigen::RowMajor>>(
      M.data(), static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(n));
  if (r.has("RAO")) d.rao = unpack_complex(r.doubles("RAO", 2 * nw * nh * n), nw, nh, n);
  if (r.has("point_x")) {
    const std::size_t np = r.dim("point");
    const auto px = r.doubles("point_x", np), py = r.doubles("point_y", np);
    for (std::size_t p = 0; p < np; ++p) d.points.emplace_back(px[p], py[p]);
    if (r.has("free_surface_elevation")) {
      d.free_surface_elevation = unpack_complex(r.doubles("free_surface_elevation", 2 * nw * nh * np), nw, nh, np);
    }
  }
  if (r.has("free_surface_grid_elevation")) {
    const std::size_t nx = r.dim("grid_x"), ny = r.dim("grid_y");
    d.grid_x = r.doubles("grid_x", nx);
    d.grid_y = r.doubles("grid_y", ny);
    d.free_surface_grid_elevation =
        unpack_complex(r.doubles("free_surface_grid_elevation", 2 * nh * nx * ny), 1, nh, nx * ny)[0];
    nc_get_att_double(r.id, r.var("free_surface_grid_elevation"), "omega", &d.grid_omega);
  }
  if (r.has("drift_force")) {
    d.drift_force = unpack_real(r.doubles("drift_force", nw * nh * n), nw, nh, n);
    d.drift_force_far_field = unpack_real(r.doubles("drift_force_far_field", nw * nh * 3), nw, nh, 3);
    const int v = r.var("drift_force");
    std::size_t len = 0;
    if (nc_inq_attlen(r.id, v, "method", &len) == NC_NOERR) {
      d.drift_method.assign(len, '\0');
      nc_get_att_text(r.id, v, "method", d.drift_method.data());
    }
  }
  d.rho = r.doubles("rho", 1)[0];
  d.g = r.doubles("g", 1)[0];
  d.water_depth = r.doubles("water_depth", 1)[0];
  d.case_file = r.text_attribute("case_file");
  d.case_text = r.text_attribute("case");
  d.inputs_digest = r.text_attribute("inputs_digest");  // "" when absent
  d.formulation = r.text_attribute("formulation");
  d.precision = r.text_attribute("precision");
  int np = 0;
  nc_get_att_int(r.id, NC_GLOBAL, "n_panels", &np);
  d.n_panels = np;
  // The run summary (absent from files written before it existed).
  d.summary = r.text_attribute("summary");
  d.termination = r.text_attribute("termination");
  d.symmetry_used = r.text_attribute("symmetry_used");
  d.lids = r.text_attribute("lids");
  if (double t = 0; nc_get_att_double(r.id, NC_GLOBAL, "wall_time_s", &t) == NC_NOERR) d.wall_time_s = t;
  return d;
}

}  // namespace abreast::io
