// Genotype: load/save (the YAML format of control/genotype_io.hpp) and the evolvable genes as a
// flat vector (control::gene_layout, the order declared once in control/genotype.hpp).
#include <nanobind/stl/filesystem.h>
#include <nanobind/stl/optional.h>
#include <nanobind/stl/string.h>
#include <nanobind/stl/vector.h>

#include <algorithm>
#include <array>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>

#include "bindings.hpp"
#include "lrwalk/control/genotype.hpp"
#include "lrwalk/control/genotype_io.hpp"
#include "lrwalk/walker/walker.hpp"

namespace lrwalk::py {

namespace {

using control::Gene;
using control::Genotype;

constexpr std::array<std::pair<Gene::Kind, const char*>, 6> kGeneKinds{
    {{Gene::Kind::walk, "walk"},
     {Gene::Kind::init, "init"},
     {Gene::Kind::t_init, "t_init"},
     {Gene::Kind::learning_rate, "learning_rate"},
     {Gene::Kind::kp, "kp"},
     {Gene::Kind::kd, "kd"}}};

Gene::Kind gene_kind(const std::string& name) {
  for (const auto& [kind, n] : kGeneKinds)
    if (name == n) return kind;
  throw std::invalid_argument("unknown gene kind '" + name +
                              "' (walk, init, t_init, learning_rate, kp, kd)");
}

// the genes of g's layout whose kind is in kinds (all when kinds is empty or absent)
std::vector<Gene> selected_genes(const Genotype& g, const std::optional<std::vector<std::string>>& kinds) {
  std::vector<Gene> genes = control::gene_layout(g);
  if (!kinds || kinds->empty()) return genes;
  std::vector<Gene::Kind> want;
  for (const std::string& k : *kinds) want.push_back(gene_kind(k));
  std::erase_if(genes, [&](const Gene& gene) {
    return std::find(want.begin(), want.end(), gene.kind) == want.end();
  });
  return genes;
}

}  // namespace

void bind_genotype(nb::module_& m) {
  nb::class_<Genotype>(m, "Genotype",
                       "A linear reactive controller: channel layout, connection mask, weights, "
                       "initiation, learning rates (control/genotype.hpp). Load one with "
                       "Genotype.load(path).")
      .def_static("load",
                  [](const std::filesystem::path& path) { return walker::load_genotype(path.string()); },
                  nb::arg("path"),
                  "Loads and validates a genotype file (YAML). Raises InputError naming file, "
                  "line and key.")
      .def_static("from_yaml", &walker::parse_genotype, nb::arg("text"),
                  nb::arg("name") = "<string>",
                  "Parses genotype YAML text (name is used in error messages).")
      .def("to_yaml", &control::genotype_to_yaml,
           "The genotype as YAML text (round-trips bit-exactly through from_yaml).")
      .def("save",
           [](const Genotype& g, const std::filesystem::path& path) {
             control::save_genotype(g, path.string());
           },
           nb::arg("path"), "Writes the genotype file atomically.")
      .def_prop_ro("model", [](const Genotype& g) { return g.layout.model; },
                   "The model whose channel layout the genotype has: '2d' or '3d'.")
      .def_prop_ro("mask_name", [](const Genotype& g) { return g.mask_name; },
                   "The connection mask's name: lpd, fil, a mask file, or custom.")
      .def_prop_ro("connections", [](const Genotype& g) { return g.mask.count(); },
                   "Number of connected weights per weight matrix.")
      .def_prop_ro("input_names", [](const Genotype& g) { return g.layout.inputs; },
                   "The controller's input channels, in layout order.")
      .def_prop_ro("network_names", [](const Genotype& g) { return g.layout.networks; },
                   "The controller's networks (one per actuator), in layout order.")
      .def("with_mask",
           [](const Genotype& g, const std::string& mask) {
             Genotype out = g;
             out.mask = control::mask_by_name(mask, g.layout);
             out.mask_name = mask;
             out.apply_mask();  // dropped weights become zero, new connections start at zero
             return out;
           },
           nb::arg("mask"),
           "A copy on another connection mask (lpd, fil or a mask file): weights both masks "
           "connect are kept, the others are zero (the bootstrap of Section 2.7.4 without noise).")
      .def("gene_names",
           [](const Genotype& g, const std::optional<std::vector<std::string>>& kinds) {
             std::vector<std::string> names;
             for (const Gene& gene : selected_genes(g, kinds)) names.push_back(gene.name);
             return names;
           },
           nb::arg("kinds") = nb::none(),
           "The names of the evolvable genes of this genotype's mask, in vector order: the "
           "connected weights of W_walk (walk.<network>.<input>), then of W_init "
           "(init.<network>.<input>), t_init, the learning rates (alpha.<network>) and, for angle "
           "output, the PD gains (kp.<network>, kd.<network>). kinds selects a subset of "
           "walk, init, t_init, learning_rate, kp, kd (order kept).")
      .def("to_vector",
           [](const Genotype& g, const std::optional<std::vector<std::string>>& kinds) {
             const std::vector<Gene> genes = selected_genes(g, kinds);
             std::vector<double> v;
             v.reserve(genes.size());
             for (const Gene& gene : genes) v.push_back(control::gene_value(g, gene));
             const std::size_t n = v.size();
             return to_numpy(std::move(v), {n});
           },
           nb::arg("kinds") = nb::none(),
           "The genes of gene_names(kinds) as a float64 vector.")
      .def("with_vector",
           [](const Genotype& g, nb::ndarray<const double, nb::ndim<1>, nb::c_contig> values,
              const std::optional<std::vector<std::string>>& kinds) {
             const std::vector<Gene> genes = selected_genes(g, kinds);
             if (values.shape(0) != genes.size())
               throw std::invalid_argument("with_vector: expected " + std::to_string(genes.size()) +
                                           " genes, got " + std::to_string(values.shape(0)));
             Genotype out = g;
             for (std::size_t i = 0; i < genes.size(); ++i)
               control::set_gene_value(out, genes[i], values(i));
             out.check();  // e.g. t_init outside [0, 2], alpha <= 0, non-finite values
             return out;
           },
           nb::arg("values"), nb::arg("kinds") = nb::none(),
           "A copy with the genes of gene_names(kinds) set from values (the inverse of "
           "to_vector). Raises ValueError for a wrong length or an invalid genotype.")
      .def("__copy__", [](const Genotype& g) { return Genotype(g); })
      .def("__deepcopy__", [](const Genotype& g, nb::handle) { return Genotype(g); }, nb::arg("memo"))
      .def("__repr__", [](const Genotype& g) {
        return "<lrwalk.Genotype model=" + g.layout.model + " mask=" + g.mask_name + " genes=" +
               std::to_string(control::gene_layout(g).size()) + ">";
      });
}

}  // namespace lrwalk::py
