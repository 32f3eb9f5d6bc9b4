// See netcdf_file.hpp.
#include "io/netcdf_file.hpp"

#include <stdexcept>

#include <netcdf.h>

#include "core/atomic_file.hpp"

namespace abreast::io {

static_assert(NetcdfFile::kGlobal == NC_GLOBAL);

void NetcdfFile::write(const std::filesystem::path& destination, const std::function<void(NetcdfFile&)>& fill) {
  write_atomically(destination, [&](const std::filesystem::path& tmp) {
    NetcdfFile nc(tmp);
    fill(nc);
    nc.close();
  });
}

NetcdfFile::NetcdfFile(const std::filesystem::path& path) : path_(path.string()) {
  check(nc_create(path_.c_str(), NC_CLOBBER | NC_NETCDF4, &id_), "cannot create");
}

NetcdfFile::~NetcdfFile() {
  if (id_ >= 0) nc_close(id_);
}

void NetcdfFile::check(int status, const std::string& what) const {
  if (status != NC_NOERR) throw std::runtime_error(path_ + ": " + what + ": " + nc_strerror(status));
}

int NetcdfFile::define_dimension(const std::string& name, std::size_t length) {
  int dim = -1;
  check(nc_def_dim(id_, name.c_str(), length, &dim), "dimension '" + name + "'");
  return dim;
}

int NetcdfFile::define(const std::string& name, int type, const std::vector<int>& dims) {
  int var = -1;
  check(nc_def_var(id_, name.c_str(), type, static_cast<int>(dims.size()), dims.data(), &var), "variable '" + name + "'");
  return var;
}

int NetcdfFile::define_double(const std::string& name, const std::vector<int>& dims) { return define(name, NC_DOUBLE, dims); }
int NetcdfFile::define_int(const std::string& name, const std::vector<int>& dims) { return define(name, NC_INT, dims); }
int NetcdfFile::define_string(const std::string& name, const std::vector<int>& dims) { return define(name, NC_STRING, dims); }

void NetcdfFile::put_attribute(int var, const std::string& name, const std::string& value) {
  check(nc_put_att_text(id_, var, name.c_str(), value.size(), value.c_str()), "attribute '" + name + "'");
}
void NetcdfFile::put_attribute(int var, const std::string& name, double value) {
  check(nc_put_att_double(id_, var, name.c_str(), NC_DOUBLE, 1, &value), "attribute '" + name + "'");
}
void NetcdfFile::put_attribute(int var, const std::string& name, const std::vector<double>& values) {
  check(nc_put_att_double(id_, var, name.c_str(), NC_DOUBLE, values.size(), values.data()), "attribute '" + name + "'");
}
void NetcdfFile::put_attribute(int var, const std::string& name, int value) {
  check(nc_put_att_int(id_, var, name.c_str(), NC_INT, 1, &value), "attribute '" + name + "'");
}

void NetcdfFile::put(int var, const std::vector<double>& values) {
  if (!values.empty()) check(nc_put_var_double(id_, var, values.data()), "writing a variable");
}
void NetcdfFile::put(int var, const std::vector<int>& values) {
  if (!values.empty()) check(nc_put_var_int(id_, var, values.data()), "writing a variable");
}
void NetcdfFile::put(int var, const std::vector<std::string>& values) {
  if (values.empty()) return;
  std::vector<const char*> p;
  for (const auto& s : values) p.push_back(s.c_str());
  check(nc_put_var_string(id_, var, p.data()), "writing a string variable");
}
void NetcdfFile::put(int var, const std::vector<std::size_t>& start, const std::vector<std::size_t>& count,
                     const double* values) {
  check(nc_put_vara_double(id_, var, start.data(), count.data(), values), "writing a hyperslab");
}

void NetcdfFile::close() {
  if (id_ < 0) return;
  const int status = nc_close(id_);
  id_ = -1;
  check(status, "closing");
}

NetcdfReader::NetcdfReader(const std::filesystem::path& path) : path_(path.string()) {
  check(nc_open(path_.c_str(), NC_NOWRITE, &id_), "cannot open");
}

NetcdfReader::~NetcdfReader() {
  if (id_ >= 0) nc_close(id_);
}

void NetcdfReader::check(int status, const std::string& what) const {
  if (status != NC_NOERR) throw std::runtime_error(path_ + ": " + what + ": " + nc_strerror(status));
}

bool NetcdfReader::has_variable(const std::string& name) const {
  int v = -1;
  return nc_inq_varid(id_, name.c_str(), &v) == NC_NOERR;
}

bool NetcdfReader::has_attribute(const std::string& name) const {
  std::size_t len = 0;
  return nc_inq_attlen(id_, NC_GLOBAL, name.c_str(), &len) == NC_NOERR;
}

int NetcdfReader::variable(const std::string& name) const {
  int v = -1;
  check(nc_inq_varid(id_, name.c_str(), &v), "variable '" + name + "'");
  return v;
}

std::size_t NetcdfReader::length(int var) const {
  int ndims = 0;
  check(nc_inq_varndims(id_, var, &ndims), "variable dimensions");
  std::vector<int> dims(static_cast<std::size_t>(ndims));
  check(nc_inq_vardimid(id_, var, dims.data()), "variable dimensions");
  std::size_t n = 1;
  for (int d : dims) {
    std::size_t len = 0;
    check(nc_inq_dimlen(id_, d, &len), "dimension length");
    n *= len;
  }
  return n;
}

std::vector<double> NetcdfReader::doubles(const std::string& name) const {
  const int v = variable(name);
  std::vector<double> out(length(v));
  if (!out.empty()) check(nc_get_var_double(id_, v, out.data()), "reading '" + name + "'");
  return out;
}

std::vector<std::string> NetcdfReader::strings(const std::string& name) const {
  const int v = variable(name);
  std::vector<char*> raw(length(v), nullptr);
  if (raw.empty()) return {};
  check(nc_get_var_string(id_, v, raw.data()), "reading strings '" + name + "'");
  std::vector<std::string> out;
  for (char* c : raw) out.emplace_back(c ? c : "");
  nc_free_string(raw.size(), raw.data());
  return out;
}

std::string NetcdfReader::text_attribute(const std::string& name) const {
  std::size_t len = 0;
  check(nc_inq_attlen(id_, NC_GLOBAL, name.c_str(), &len), "attribute '" + name + "'");
  std::string s(len, '\0');
  if (len > 0) check(nc_get_att_text(id_, NC_GLOBAL, name.c_str(), s.data()), "attribute '" + name + "'");
  return s;
}

double NetcdfReader::double_attribute(const std::string& name) const {
  double x = 0.0;
  check(nc_get_att_double(id_, NC_GLOBAL, name.c_str(), &x), "attribute '" + name + "'");
  return x;
}

}  // namespace abreast::io
