#pragma once
// What a case describes geometrically: a CVCA from the paper's design variables ([cvca]) or a
// generic problem, and the problem at any coil position x. Built by vca::casefile::load_case (the
// only reader of case files); libraries take a Model and option structs, never the parsed file.
#include <map>
#include <optional>
#include <string>

#include <vca/mesh/cvca.hpp>
#include <vca/mesh/problem.hpp>

namespace vca::mesh {

struct Model {
  std::string name;
  std::string description;
  std::string source;              ///< the case file, for messages (may be empty)
  std::optional<CvcaParams> cvca;  ///< set for a [cvca] case
  Problem base;                    ///< generic: the problem; cvca: the problem at cvca->x

  /// The problem with the coil at position @p x [m] (generic cases: regions and coil windows
  /// marked `moves` are shifted by x - default_x(); the boundary is the base problem's).
  Problem problem_at(double x, CoilModel model = CoilModel::Conforming) const;
  double default_x() const { return cvca ? cvca->x : 0.0; }
  /// The stroke [0, s] of a CVCA; generic cases have none.
  std::optional<double> stroke() const { return cvca ? std::optional(cvca->s) : std::nullopt; }
  /// The one check of a coil position @p x [m] given under @p key (e.g. "--x", "sweep"): a finite
  /// number; for a CVCA inside the stroke [0, s] (check_in_stroke); for a generic case, once the
  /// domain is complete, with every moving region inside it. Throws InputError naming @p key and
  /// this model's source file.
  void check_position(double x, const std::string& key) const;
};

/// Complete a problem's domain for the model extent @p extent (the bounding box over every
/// position it will be solved at): the automatic semicircle or box of the boundary, the automatic
/// mesh sizes, then Problem::finalise(). InputError naming @p source if a region lies outside.
void complete_domain(Problem& pb, const Box& extent, const std::string& source);

/// A [cvca] model exactly as load_case builds one: the problem at p.x with @p materials, the
/// user's mesh controls @p user_mesh over the CVCA defaults, the boundary @p boundary completed
/// over the coil's travel band. InputError (naming @p source) when p cannot make an actuator.
Model cvca_model(const CvcaParams& p, const std::map<std::string, MaterialSpec>& materials,
                 const MeshControls& user_mesh, const BoundarySpec& boundary, const std::string& name,
                 const std::string& source);

}  // namespace vca::mesh
