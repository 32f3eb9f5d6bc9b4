// Python bindings of the studies (src/study): the frequency-domain sweep of `abreast solve`
// (study::run_frequency_study) and the multibody run of `abreast simulate`
// (study::run_simulation), each from a case file or from YAML text (a dict is turned into
// text first, cases.cpp), parsed by the CLI's parsers, its results written with the CLI's
// writers (io::write_netcdf, io::write_simulation) to the file the Python layer names — a
// temporary file it loads into an xarray.Dataset and deletes, so the Dataset is the CLI's
// file by construction.
// Threads: the GIL is released while the study runs (its OpenMP and OpenBLAS threads never
// call Python); the progress callback, called by the study on the calling thread between
// frequencies or step batches, takes the GIL back, checks for Ctrl-C (KeyboardInterrupt
// aborts the study through the callback's exception) and calls the Python function.
// Depends on: pybind11, io (case, scenario, dataset, simulation output), study.
#include <filesystem>
#include <string>

#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include "bindings.hpp"
#include "io/dataset.hpp"
#include "io/frequency_case.hpp"
#include "io/scenario_yaml.hpp"
#include "io/simulation_output.hpp"
#include "study/frequency_study.hpp"
#include "study/scenario_runs.hpp"
#include "study/simulation_study.hpp"

namespace abreast::python {
namespace {

// `callback` (None or callable(done, total, detail)) must outlive the study: the binding's
// argument does. A handle, not an object, so that copies of the std::function made without
// the GIL touch no reference count.
study::ProgressCallback progress_of(py::handle callback) {
  return [callback](int done, int total, const std::string& detail) {
    py::gil_scoped_acquire gil;
    if (PyErr_CheckSignals() != 0) throw py::error_already_set();
    if (!callback.is_none()) callback(done, total, detail);
  };
}

// kind "file": value is the path; kind "text": value is the YAML, source names it.
io::FrequencyCase read_case(const std::string& kind, const std::string& value, const std::string& source) {
  return kind == "file" ? io::read_frequency_case(value) : io::parse_frequency_case(value, source);
}

io::Scenario read_scenario(const std::string& kind, const std::string& value, const std::string& source) {
  return kind == "file" ? io::read_scenario(value) : io::parse_scenario(value, source);
}

}  // namespace

void register_studies(py::module_& m) {
  m.def(
      "_solve",
      [](const std::string& kind, const std::string& value, const std::string& source,
         const std::filesystem::path& output, py::object progress, bool use_symmetry, double max_wall_time_s) {
        const io::FrequencyCase c = read_case(kind, value, source);
        study::FrequencyStudyOptions options;
        options.use_symmetry = use_symmetry;
        options.max_wall_time_s = max_wall_time_s;
        if (std::string why; !options.is_valid(&why)) throw InputError("abreast.solve", why);
        study::FrequencyStudyResult r;
        {
          py::gil_scoped_release release;
          r = study::run_frequency_study(c, options, progress_of(progress));
          io::write_netcdf(r.dataset, output);
        }
        return r.summary.warnings;
      },
      py::arg("kind"), py::arg("value"), py::arg("source"), py::arg("output"), py::arg("progress"),
      py::arg("use_symmetry"), py::arg("max_wall_time_s"),
      "Run the frequency study of a case (kind 'file' or 'text') and write its NetCDF to output; returns the "
      "warnings the CLI prints");
  m.def(
      "_simulate",
      [](const std::string& kind, const std::string& value, const std::string& source,
         const std::filesystem::path& output, py::object progress, bool stop_on_non_finite, double max_wall_time_s) {
        const io::Scenario sc = read_scenario(kind, value, source);
        study::SimulationOptions options;
        options.stop_on_non_finite = stop_on_non_finite;
        options.max_wall_time_s = max_wall_time_s;
        options.progress_updates = 100;
        if (std::string why; !options.is_valid(&why)) throw InputError("abreast.simulate", why);
        std::vector<std::string> warnings;
        {
          py::gil_scoped_release release;
          const study::SimulationResult r = study::run_simulation(sc, options, progress_of(progress));
          io::OutputAttributes attributes = study::output_attributes(kind == "file" ? value : source, r);
          attributes.scenario_identity = study::scenario_identity(sc);  // as `abreast simulate` writes it
          io::write_simulation(output, r.record, attributes);
          warnings = r.summary.warnings;
        }
        return warnings;
      },
      py::arg("kind"), py::arg("value"), py::arg("source"), py::arg("output"), py::arg("progress"),
      py::arg("stop_on_non_finite"), py::arg("max_wall_time_s"),
      "Run a multibody scenario (kind 'file' or 'text') and write its NetCDF to output; returns the warnings");
}

}  // namespace abreast::python
