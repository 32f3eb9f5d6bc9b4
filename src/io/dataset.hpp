// The NetCDF form of the hydrodynamic database (hydro::Database, hydro/database.hpp) in
// Capytaine's layout (docs/design/INTERFACES.md "NetCDF results"): dimensions omega,
// wave_direction, radiating_dof, influenced_dof (strings BODY__Surge ...), complex = [re, im],
// point, body; complex values split along a leading `complex` dimension. io::Dataset is the
// same type under its earlier name.
// Depends on: hydro/database; netCDF-C through io/netcdf_file.
#pragma once

#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "hydro/database.hpp"

namespace abreast::io {

/// The database type lives in the physics layer (hydro/database.hpp); io serialises it.
using Dataset = hydro::Database;
using hydro::DriftTable;
using hydro::drift_table;

/// Writes `d` to `path` atomically (NetCDF-4).
void write_netcdf(const Dataset& d, const std::filesystem::path& path);

/// Reads a file written by write_netcdf (InputError naming the file and the variable
/// when something is missing).
Dataset read_netcdf(const std::filesystem::path& path);

}  // namespace abreast::io
