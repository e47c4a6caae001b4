#pragma once
// A fixed lattice of sample points over chosen mesh regions, located once per mesh, evaluated
// for every solution (docs/theory.md (T3.10)). The lattice does not depend on the mesh: spacing
// delta, cell centres (r0 + (i + 1/2) delta, z0 + (j + 1/2) delta) over each region's bounding
// box; a centre belongs to the region of the element that contains it. Region-restricted
// averages over discs (T3.11) use prefix sums along lattice rows: O(disc rows) per centre.
#include <cstddef>
#include <string>
#include <vector>

#include <Eigen/Core>

#include <vca/mesh/tri_mesh.hpp>

namespace vca::postproc {

/// The samples of one region on its own lattice.
struct RegionLattice {
  int region = -1;
  double r0 = 0, z0 = 0, delta = 0;  ///< lattice origin (cell corner) and spacing [m]
  int ni = 0, nj = 0;                ///< cells along r and z
  std::vector<int> sample_of_cell;   ///< ni * nj, row-major in j; -1 = not in the region
  std::vector<std::size_t> samples;  ///< indices into FieldSampler's sample list
};

class FieldSampler {
 public:
  /// @param regions mesh region indices to sample (each on its own lattice)
  /// @param delta   lattice spacing [m]; a region whose bounding box would need more than
  ///                @p max_cells cells gets a coarser spacing (logged)
  FieldSampler(const mesh::TriMesh& mesh, const std::vector<int>& regions, double delta,
               std::size_t max_cells = 4'000'000);

  std::size_t size() const { return element_.size(); }
  const std::vector<RegionLattice>& lattices() const { return lattices_; }
  const mesh::Point& point(std::size_t s) const { return point_[s]; }
  std::size_t element(std::size_t s) const { return element_[s]; }

  /// B_h (T2.2) at every sample [T].
  void evaluate_B(const Eigen::VectorXd& A, std::vector<Eigen::Vector2d>& B) const;

  /// Disc averages (T3.11) of values @p v given per sample of lattice @p L (in L.samples order)
  /// over the samples of L within distance @p radius of each centre (same region, area-weighted:
  /// the plain lattice mean). Returns one value per sample of L (in L.samples order).
  std::vector<double> disc_average(const RegionLattice& L, const std::vector<double>& v, double radius) const;
  /// The same disc average for one centre only: sample number @p i of L (0-based in L.samples).
  double disc_average_at(const RegionLattice& L, const std::vector<double>& v, double radius, std::size_t i) const;

 private:
  const mesh::TriMesh& mesh_;
  std::vector<RegionLattice> lattices_;
  std::vector<mesh::Point> point_;
  std::vector<std::size_t> element_;
  int nb_ = 3;
  std::vector<int> nodes_;    ///< size() * nb_
  std::vector<double> G_;     ///< size() * nb_ * 2: B = sum_i a_i G_i (T2.2)
};

}  // namespace vca::postproc
