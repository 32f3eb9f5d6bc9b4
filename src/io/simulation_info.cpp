// See simulation_info.hpp.
#include "io/simulation_info.hpp"

#include <netcdf.h>

#include "core/error.hpp"

namespace abreast::io {
namespace {

struct File {
  int id = -1;
  ~File() {
    if (id >= 0) nc_close(id);
  }
  bool has(const char* name) const {
    int v;
    return nc_inq_varid(id, name, &v) == NC_NOERR;
  }
  // A 1-D string variable; empty when absent or not strings.
  std::vector<std::string> strings(const char* name) const {
    int v = -1, nd = 0, type = 0;
    if (nc_inq_varid(id, name, &v) != NC_NOERR || nc_inq_varndims(id, v, &nd) != NC_NOERR || nd != 1 ||
        nc_inq_vartype(id, v, &type) != NC_NOERR || type != NC_STRING)
      return {};
    int d = -1;
    std::size_t n = 0;
    if (nc_inq_vardimid(id, v, &d) != NC_NOERR || nc_inq_dimlen(id, d, &n) != NC_NOERR || n == 0) return {};
    std::vector<char*> raw(n, nullptr);
    if (nc_get_var_string(id, v, raw.data()) != NC_NOERR) return {};
    std::vector<std::string> out;
    for (char* s : raw) out.emplace_back(s ? s : "");
    nc_free_string(n, raw.data());
    return out;
  }
};

}  // namespace

SimulationFileInfo read_simulation_info(const std::filesystem::path& path) {
  File f;
  if (nc_open(path.string().c_str(), NC_NOWRITE, &f.id) != NC_NOERR) {
    f.id = -1;
    throw InputError(path.string(), "cannot open as NetCDF", "a file written by abreast solve or abreast simulate");
  }
  SimulationFileInfo info;
  info.simulation = f.has("time") && !f.has("omega");
  if (!info.simulation) return info;
  info.bodies = f.strings("body");
  info.motion = f.has("motion");
  if (f.has("retardation_kernel") && f.has("kernel_time")) info.kernel_dofs = f.strings("radiating_dof");
  return info;
}

}  // namespace abreast::io
