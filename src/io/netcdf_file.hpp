// A small RAII wrapper over the netCDF-C API for writing results (NetCDF-4 format).
// NetcdfFile::write() creates the file at a temporary path beside the destination and
// renames it over the destination only when complete (core/atomic_file.hpp), so a failed
// run leaves no partial file. Errors throw std::runtime_error carrying nc_strerror's text.
// Generic: used by the simulation output and the frequency-domain results writer.
// NetcdfReader reads whole variables and attributes back (the simulation checkpoint).
#pragma once

#include <cstddef>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace abreast::io {

class NetcdfFile {
 public:
  /// Global attributes use this variable id.
  static constexpr int kGlobal = -1;  // NC_GLOBAL

  /// Creates `destination` atomically: `fill` defines and writes everything.
  static void write(const std::filesystem::path& destination, const std::function<void(NetcdfFile&)>& fill);

  /// Creates (clobbers) a NetCDF-4 file at `path`. Prefer write().
  explicit NetcdfFile(const std::filesystem::path& path);
  ~NetcdfFile();
  NetcdfFile(const NetcdfFile&) = delete;
  NetcdfFile& operator=(const NetcdfFile&) = delete;

  int define_dimension(const std::string& name, std::size_t length);
  int define_double(const std::string& name, const std::vector<int>& dims);
  int define_int(const std::string& name, const std::vector<int>& dims);
  int define_string(const std::string& name, const std::vector<int>& dims);

  void put_attribute(int var, const std::string& name, const std::string& value);
  void put_attribute(int var, const std::string& name, double value);
  void put_attribute(int var, const std::string& name, const std::vector<double>& values);
  void put_attribute(int var, const std::string& name, int value);

  /// Whole variables (row-major, the last dimension fastest).
  void put(int var, const std::vector<double>& values);
  void put(int var, const std::vector<int>& values);
  void put(int var, const std::vector<std::string>& values);
  /// A hyperslab of a double variable.
  void put(int var, const std::vector<std::size_t>& start, const std::vector<std::size_t>& count,
           const double* values);

  /// Writes everything out and closes; the destructor closes too, silently.
  void close();

 private:
  int define(const std::string& name, int type, const std::vector<int>& dims);
  void check(int status, const std::string& what) const;
  int id_ = -1;
  std::string path_;
};

/// Read-only access to a NetCDF file: whole variables and attributes by name. Errors throw
/// std::runtime_error naming the file and what was missing (with nc_strerror's text).
class NetcdfReader {
 public:
  explicit NetcdfReader(const std::filesystem::path& path);
  ~NetcdfReader();
  NetcdfReader(const NetcdfReader&) = delete;
  NetcdfReader& operator=(const NetcdfReader&) = delete;

  bool has_variable(const std::string& name) const;
  bool has_attribute(const std::string& name) const;  ///< global attribute
  /// The whole variable as doubles (row-major, the last dimension fastest).
  std::vector<double> doubles(const std::string& name) const;
  /// A NetCDF-4 string variable.
  std::vector<std::string> strings(const std::string& name) const;
  /// Global attributes.
  std::string text_attribute(const std::string& name) const;
  double double_attribute(const std::string& name) const;

 private:
  int variable(const std::string& name) const;
  std::size_t length(int var) const;
  void check(int status, const std::string& what) const;
  int id_ = -1;
  std::string path_;
};

}  // namespace abreast::io
