// Two NetCDF files compared variable by variable, for the tests that hold a file written
// through the public API to the one `abreast simulate` writes: the same variables (names,
// types, dimension names and lengths, attributes) with bit-identical values, and the same
// global attributes but the named ones (the run's timings). Reads with the netCDF C library
// directly, not through the project's io layer whose writer is under test.
#pragma once

#include <cstring>
#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <netcdf.h>

namespace abreast::test {

class NcReader {
 public:
  explicit NcReader(const std::filesystem::path& p) { EXPECT_EQ(nc_open(p.c_str(), NC_NOWRITE, &id_), NC_NOERR) << p; }
  ~NcReader() {
    if (id_ >= 0) nc_close(id_);
  }
  NcReader(const NcReader&) = delete;
  NcReader& operator=(const NcReader&) = delete;
  int id() const { return id_; }

  std::vector<std::string> variables() const {
    int n = 0;
    nc_inq_nvars(id_, &n);
    std::vector<std::string> out;
    for (int v = 0; v < n; ++v) out.push_back(var_name(v));
    return out;
  }
  int var(const std::string& name) const {
    int v = -1;
    return nc_inq_varid(id_, name.c_str(), &v) == NC_NOERR ? v : -1;
  }
  std::string var_name(int v) const {
    char name[NC_MAX_NAME + 1] = {};
    nc_inq_varname(id_, v, name);
    return name;
  }
  /// "name=length" per dimension of variable v.
  std::vector<std::string> dims(int v) const {
    int nd = 0, d[NC_MAX_VAR_DIMS];
    nc_inq_var(id_, v, nullptr, nullptr, &nd, d, nullptr);
    std::vector<std::string> out;
    for (int k = 0; k < nd; ++k) {
      char name[NC_MAX_NAME + 1] = {};
      std::size_t len = 0;
      nc_inq_dim(id_, d[k], name, &len);
      out.push_back(std::string(name) + "=" + std::to_string(len));
    }
    return out;
  }
  std::size_t count(int v) const {
    int nd = 0, d[NC_MAX_VAR_DIMS];
    nc_inq_var(id_, v, nullptr, nullptr, &nd, d, nullptr);
    std::size_t n = 1;
    for (int k = 0; k < nd; ++k) {
      std::size_t len = 0;
      nc_inq_dimlen(id_, d[k], &len);
      n *= len;
    }
    return n;
  }
  nc_type type(int v) const {
    nc_type t = NC_NAT;
    nc_inq_vartype(id_, v, &t);
    return t;
  }
  std::vector<double> doubles(const std::string& name) const {
    const int v = var(name);
    EXPECT_GE(v, 0) << name;
    if (v < 0) return {};
    std::vector<double> out(count(v));
    if (!out.empty()) {
      EXPECT_EQ(nc_get_var_double(id_, v, out.data()), NC_NOERR) << name;
    }
    return out;
  }
  std::vector<std::string> strings(const std::string& name) const {
    const int v = var(name);
    EXPECT_GE(v, 0) << name;
    if (v < 0) return {};
    std::vector<char*> raw(count(v), nullptr);
    std::vector<std::string> out;
    if (!raw.empty() && nc_get_var_string(id_, v, raw.data()) == NC_NOERR) {
      for (char* s : raw) out.emplace_back(s ? s : "");
      nc_free_string(raw.size(), raw.data());
    }
    return out;
  }
  /// Attribute `a` of variable v (NC_GLOBAL for the file) as bytes, strings joined by '\n'.
  std::string attribute(int v, const std::string& a) const {
    nc_type t = NC_NAT;
    std::size_t len = 0;
    if (nc_inq_att(id_, v, a.c_str(), &t, &len) != NC_NOERR) return "(missing)";
    if (t == NC_STRING) {
      std::vector<char*> raw(len, nullptr);
      nc_get_att_string(id_, v, a.c_str(), raw.data());
      std::string out = "string:";
      for (char* s : raw) out += std::string(s ? s : "") + "\n";
      nc_free_string(len, raw.data());
      return out;
    }
    std::size_t size = 0;
    nc_inq_type(id_, t, nullptr, &size);
    std::string out(len * size, '\0');
    if (!out.empty()) nc_get_att(id_, v, a.c_str(), out.data());
    return std::to_string(t) + ":" + out;
  }
  std::vector<std::string> attribute_names(int v) const {
    int n = 0;
    if (v == NC_GLOBAL)
      nc_inq_natts(id_, &n);
    else
      nc_inq_varnatts(id_, v, &n);
    std::vector<std::string> out;
    for (int k = 0; k < n; ++k) {
      char name[NC_MAX_NAME + 1] = {};
      nc_inq_attname(id_, v, k, name);
      out.push_back(name);
    }
    return out;
  }

 private:
  int id_ = -1;
};

/// Every variable of `reference` is in `file` with the same dims, type, attributes and
/// bit-identical values (doubles compared as bit patterns: NaN = NaN), and nothing more;
/// the global attributes are equal but `skip_global`.
inline void expect_same_file(const std::filesystem::path& file, const std::filesystem::path& reference,
                             const std::set<std::string>& skip_global) {
  const NcReader a(file), b(reference);
  const std::vector<std::string> va = a.variables(), vb = b.variables();
  EXPECT_EQ(std::set<std::string>(va.begin(), va.end()), std::set<std::string>(vb.begin(), vb.end()));
  for (const auto& name : vb) {
    const int x = a.var(name), y = b.var(name);
    if (x < 0) {
      ADD_FAILURE() << file << " lacks " << name;
      continue;
    }
    EXPECT_EQ(a.dims(x), b.dims(y)) << name;
    ASSERT_EQ(a.type(x), b.type(y)) << name;
    EXPECT_EQ(a.attribute_names(x), b.attribute_names(y)) << name;
    for (const auto& at : b.attribute_names(y)) EXPECT_EQ(a.attribute(x, at), b.attribute(y, at)) << name << "." << at;
    if (b.type(y) == NC_STRING) {
      EXPECT_EQ(a.strings(name), b.strings(name)) << name;
    } else {
      const std::vector<double> p = a.doubles(name), q = b.doubles(name);
      ASSERT_EQ(p.size(), q.size()) << name;
      std::size_t differ = 0, first = p.size();
      for (std::size_t i = 0; i < p.size(); ++i)
        if (std::memcmp(&p[i], &q[i], sizeof(double)) != 0) differ += 1, first = std::min(first, i);
      EXPECT_EQ(differ, 0u) << name << ": " << differ << " of " << p.size() << " values differ, first at " << first
                            << (first < p.size() ? ": " + std::to_string(p[first]) + " vs " + std::to_string(q[first]) : "");
    }
  }
  const std::vector<std::string> ga = a.attribute_names(NC_GLOBAL), gb = b.attribute_names(NC_GLOBAL);
  EXPECT_EQ(ga, gb);
  for (const auto& at : gb)
    if (!skip_global.count(at)) {
      EXPECT_EQ(a.attribute(NC_GLOBAL, at), b.attribute(NC_GLOBAL, at)) << "global " << at;
    }
}

}  // namespace abreast::test
