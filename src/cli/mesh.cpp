// `abreast mesh box|cylinder|sphere|wigley|info|convert` (docs/design/INTERFACES.md, "Command line").
// Thin layer: parses options, calls the mesh module, prints or writes. Bad input becomes
// an InputError naming the option or the file (exit 2).
#include <iostream>
#include <memory>
#include <stdexcept>

#include <fmt/format.h>

#include "cli/command.hpp"
#include "cli/options.hpp"
#include "cli/summary.hpp"
#include "core/error.hpp"
#include "mesh/clip.hpp"
#include "mesh/generators.hpp"
#include "mesh/mesh_io.hpp"
#include "mesh/ship_hull.hpp"

namespace abreast::cli {
namespace {

struct GeneratorArgs {
  double length = 0, beam = 0, draft = 0, radius = 0, panel_size = 0.1, grading = 1.0;
  std::string center = "0,0,0";
  std::string output;
  bool binary = false;
};

void write_generated(const mesh::Mesh& m, const GeneratorArgs& a) {
  mesh::WriteOptions w;
  w.stl_binary = a.binary;
  mesh::write_mesh(m, a.output, w);
  std::cout << fmt::format("wrote {} ({} panels, {} vertices)\n", a.output, m.n_panels(), m.n_vertices());
}

// Kernel argument checks throw std::invalid_argument naming the parameter: report them
// against the command.
template <class F>
mesh::Mesh generate(const std::string& what, F&& make) {
  try {
    return make();
  } catch (const std::invalid_argument& e) {
    throw InputError("abreast mesh " + what, e.what());
  }
}

void add_common(CLI::App* cmd, GeneratorArgs& a) {
  cmd->add_option("--panel-size", a.panel_size, "Target panel size, m (default 0.1)")->check(positive_finite());
  cmd->add_option("-o,--output", a.output, "Output mesh: .gdf .dat .stl .msh .vtk")->required();
  cmd->add_flag("--binary", a.binary, "Write binary STL");
}

void setup_mesh(CLI::App& app) {
  auto* mesh_cmd = app.add_subcommand("mesh", "Generate, inspect and convert meshes");
  mesh_cmd->require_subcommand(1);
  auto args = std::make_shared<GeneratorArgs>();

  auto* box = mesh_cmd->add_subcommand("box", "Rectangular box (barge): sides and bottom below z = 0");
  box->add_option("--length", args->length, "Length along x, m")->required()->check(positive_finite());
  box->add_option("--beam", args->beam, "Beam along y, m")->required()->check(positive_finite());
  box->add_option("--draft", args->draft, "Draft, m")->required()->check(positive_finite());
  box->add_option("--grading", args->grading,
                  "Panels this many times smaller at edges and waterline than mid-face (default 1: uniform)")
      ->check(positive_finite());
  add_common(box, *args);
  box->callback([args] {
    const auto m = generate("box", [&] {
      return mesh::make_box(args->length, args->beam, args->draft, args->panel_size, {args->grading});
    });
    write_generated(m, *args);
  });

  auto* cyl = mesh_cmd->add_subcommand("cylinder", "Vertical circular cylinder: side and bottom below z = 0");
  cyl->add_option("--radius", args->radius, "Radius, m")->required()->check(positive_finite());
  cyl->add_option("--draft", args->draft, "Draft, m")->required()->check(positive_finite());
  add_common(cyl, *args);
  cyl->callback([args] {
    write_generated(generate("cylinder", [&] { return mesh::make_cylinder(args->radius, args->draft, args->panel_size); }),
                    *args);
  });

  auto* sph = mesh_cmd->add_subcommand("sphere", "Sphere; clipped at z = 0 when it pierces the surface");
  sph->add_option("--radius", args->radius, "Radius, m")->required()->check(positive_finite());
  sph->add_option("--center", args->center, "Centre x,y,z, m (default 0,0,0: a floating hemisphere)");
  add_common(sph, *args);
  sph->callback([args] {
    const auto c = parse_vec3("--center", args->center);
    write_generated(generate("sphere", [&] { return mesh::make_sphere(args->radius, c, args->panel_size); }), *args);
  });

  auto* wig = mesh_cmd->add_subcommand("wigley", "Wigley hull y = (B/2)(1 - (2x/L)^2)(1 - (z/T)^2)");
  wig->add_option("--length", args->length, "Length, m")->required()->check(positive_finite());
  wig->add_option("--beam", args->beam, "Beam, m")->required()->check(positive_finite());
  wig->add_option("--draft", args->draft, "Draft, m")->required()->check(positive_finite());
  add_common(wig, *args);
  wig->callback([args] {
    write_generated(generate("wigley", [&] {
                      return mesh::make_wigley(args->length, args->beam, args->draft, args->panel_size);
                    }),
                    *args);
  });

  auto ship = std::make_shared<mesh::ShipForm>();
  auto ship_origin = std::make_shared<std::string>("keel");
  auto* shp = mesh_cmd->add_subcommand("ship", "Closed ship hull from main particulars (docs/stability.md)");
  shp->add_option("--length", ship->length, "Length, m")->required()->check(positive_finite());
  shp->add_option("--beam", ship->beam, "Beam, m")->required()->check(positive_finite());
  shp->add_option("--depth", ship->depth, "Depth to the deck, m")->required()->check(positive_finite());
  shp->add_option("--draft", ship->draft, "Design draft (where CB applies), m")->required()->check(positive_finite());
  shp->add_option("--block-coefficient", ship->block_coefficient, "CB at the draft")->required()->check(positive_finite());
  shp->add_option("--bilge-radius", ship->bilge_radius, "Bilge radius, m (default 0)");
  shp->add_option("--parallel-midbody", ship->parallel_midbody, "Fraction of L (default 0.5)");
  shp->add_option("--entrance", ship->entrance, "Share of the rest of L forward of the midbody (default 0.5)");
  shp->add_option("--transom", ship->transom, "Stern half-breadth / half-beam (default 0)");
  shp->add_option("--origin", *ship_origin, "keel (default: ship axes) or waterline (z = 0 at the draft, for clip)");
  shp->add_option("-o,--output", args->output, "Output mesh: .gdf .dat .stl .msh .vtk")->required();
  shp->callback([ship, ship_origin, args] {
    if (*ship_origin != "keel" && *ship_origin != "waterline")
      throw InputError("--origin", "'" + *ship_origin + "'", "keel or waterline");
    mesh::Mesh m = generate("ship", [&] { return mesh::make_ship_hull(*ship); });
    if (*ship_origin == "waterline") {
      std::vector<mesh::Vec3> v = m.vertices();
      for (auto& p : v) p.z() -= ship->draft;
      m = mesh::Mesh(std::move(v), m.faces(), {}, m.name());
    }
    write_generated(m, *args);
  });

  auto* info = mesh_cmd->add_subcommand("info", "Panels, area, volume, waterline, symmetry and quality warnings");
  auto info_file = std::make_shared<std::string>();
  auto info_fix = std::make_shared<bool>(false);
  auto info_out = std::make_shared<std::string>();
  info->add_option("file", *info_file, "Mesh file")->required();
  info->add_flag("--fix", *info_fix, "Reorient inward or inconsistent normals (write the result with -o)");
  info->add_option("-o,--output", *info_out, "Where --fix writes the repaired mesh");
  info->callback([info_file, info_fix, info_out] {
    if (*info_fix && info_out->empty()) {
      throw InputError("--fix", "no output file given", "-o FILE for the repaired mesh");
    }
    const mesh::Mesh m = mesh::read_mesh(*info_file);
    std::cout << mesh_summary(m, *info_file);
    if (*info_fix) {
      const mesh::Mesh fixed = fix_mesh(m);
      mesh::write_mesh(fixed, *info_out);
      std::cout << fmt::format("wrote {} (normals reoriented)\n", *info_out);
    }
  });

  auto* conv = mesh_cmd->add_subcommand("convert", "Convert between .gdf .dat .stl .msh .vtk (format from the extension)");
  auto conv_in = std::make_shared<std::string>();
  auto conv_out = std::make_shared<std::string>();
  auto conv_binary = std::make_shared<bool>(false);
  conv->add_option("input", *conv_in, "Input mesh")->required();
  conv->add_option("-o,--output", *conv_out, "Output mesh")->required();
  conv->add_flag("--binary", *conv_binary, "Write binary STL");
  conv->callback([conv_in, conv_out, conv_binary] {
    const mesh::Mesh m = mesh::read_mesh(*conv_in);
    mesh::WriteOptions w;
    w.stl_binary = *conv_binary;
    mesh::write_mesh(m, *conv_out, w);
    std::cout << fmt::format("wrote {} ({} panels)\n", *conv_out, m.n_panels());
  });
}

void setup_clip(CLI::App& mesh_cmd) {
  auto* clip = mesh_cmd.add_subcommand("clip", "Keep the part of a hull below z = 0 (its wetted surface)");
  auto in = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>();
  auto z0 = std::make_shared<double>(0.0);
  clip->add_option("input", *in, "Input mesh (e.g. a closed hull with its deck)")->required();
  clip->add_option("-o,--output", *out, "Output mesh")->required();
  clip->add_option("--z", *z0, "Height of the cutting plane, m (default 0: the free surface)")->check(finite());
  clip->callback([in, out, z0] {
    const mesh::Mesh m = mesh::read_mesh(*in).expanded();
    const mesh::Mesh wet = mesh::clip_at_free_surface(m, *z0);
    if (wet.empty()) throw InputError(*in, "no panel lies below the cutting plane", "a hull that reaches below z");
    mesh::write_mesh(wet, *out);
    std::cout << fmt::format("wrote {} ({} of {} panels kept or cut)\n", *out, wet.n_panels(), m.n_panels());
  });
}

const CommandRegistration kMesh(10, [](CLI::App& app) {
  setup_mesh(app);
  setup_clip(*app.get_subcommand("mesh"));
});

}  // namespace
}  // namespace abreast::cli
