// SPDX-License-Identifier: GPL-3.0-or-later
// hmat-oss's H-LU behind seabem/solver/hierarchical_lu.hpp (its C interface, complex doubles).
#include "seabem/solver/hierarchical_lu.hpp"

#include <hmat/hmat.h>

#include <string>

#include "seabem/error.hpp"

namespace seabem::solver {

using cplx = std::complex<double>;

struct HierarchicalLu::Library {
  hmat_interface_t api{};
  hmat_cluster_tree_t* tree = nullptr;
  hmat_matrix_t* matrix = nullptr;
  Library() {
    hmat_init_default_interface(&api, HMAT_DOUBLE_COMPLEX);
    api.init();
  }
  ~Library() {
    if (matrix) api.destroy(matrix);
    if (tree) hmat_delete_cluster_tree(tree);
    api.finalize();
  }
  Library(const Library&) = delete;
  Library& operator=(const Library&) = delete;
};

namespace {

/// What the library's callbacks see: the generator and the first failure (exceptions must not
/// cross its C frames).
struct Context {
  const HierarchicalLu::Generator* generator = nullptr;
  std::string failure;
};

struct PreparedBlock {
  Context* context = nullptr;
  int row_start = 0, col_start = 0;
};

void prepare(int row_start, int, int col_start, int, int*, int*, int*, int*, void* context, hmat_block_info_t* info) {
  info->user_data = new PreparedBlock{static_cast<Context*>(context), row_start, col_start};
  info->release_user_data = [](void* data) { delete static_cast<PreparedBlock*>(data); };
}

/// A sub-block of the prepared block (whole, one row or one column), column-major into out.
void compute(void* data, int row, int rows, int col, int cols, void* out) {
  const auto* b = static_cast<const PreparedBlock*>(data);
  Eigen::Map<Eigen::MatrixXcd> M(static_cast<cplx*>(out), rows, cols);
  if (!b->context->failure.empty()) {
    M.setZero();
    return;
  }
  try {
    Eigen::MatrixXcd block(rows, cols);
    const int r0 = b->row_start + row, c0 = b->col_start + col;
    (*b->context->generator)(r0, r0 + rows, c0, c0 + cols, block);
    M = block;
  } catch (const std::exception& e) {
    b->context->failure = e.what();
    M.setZero();
  }
}

}  // namespace

HierarchicalLu::HierarchicalLu(const Mesh& panels, double tolerance, double eta, int leaf_size)
    : lib_(std::make_unique<Library>()), tolerance_(tolerance), eta_(eta) {
  std::vector<unsigned> offsets, spans;
  for (int i = 0; i < panels.panel_count(); ++i) {
    for (int k = 0; k < panels.vertex_count(i); ++k) spans.push_back(static_cast<unsigned>(panels.faces(i, k)));
    offsets.push_back(static_cast<unsigned>(spans.size()));
  }
  Points vertices = panels.vertices;  // row-major x, y, z per vertex
  hmat_clustering_algorithm_t* median = hmat_create_clustering_median();
  hmat_clustering_algorithm_t* algo = hmat_create_clustering_max_dof(median, leaf_size);
  hmat_cluster_tree_builder_t* builder = hmat_create_cluster_tree_builder(algo);
  hmat_cluster_tree_create_context_t c{};
  c.dimension = 3;
  c.number_of_points = static_cast<unsigned>(panels.vertex_count());
  c.coordinates = vertices.data();
  c.number_of_dof = static_cast<unsigned>(panels.panel_count());
  c.span_offsets = offsets.data();
  c.spans = spans.data();
  c.builder = builder;
  lib_->tree = hmat_create_cluster_tree_generic(&c);
  hmat_delete_cluster_tree_builder(builder);
  hmat_delete_clustering(algo);
  hmat_delete_clustering(median);
  SEABEM_REQUIRE(lib_->tree != nullptr, "H-LU (hmat-oss): no cluster tree");
  const int* order = hmat_cluster_get_indices(lib_->tree);
  order_.assign(order, order + panels.panel_count());
}

HierarchicalLu::~HierarchicalLu() = default;

void HierarchicalLu::assemble(const Generator& generator) {
  SEABEM_REQUIRE(lib_->matrix == nullptr, "H-LU: assembled twice");
  hmat_admissibility_t* admissibility = hmat_create_admissibility_standard(eta_);
  lib_->matrix = lib_->api.create_empty_hmatrix_admissibility(lib_->tree, lib_->tree, 0, admissibility);
  hmat_delete_admissibility(admissibility);
  SEABEM_REQUIRE(lib_->matrix != nullptr, "H-LU (hmat-oss): no matrix");
  lib_->api.set_low_rank_epsilon(lib_->matrix, tolerance_);
  Context context{&generator, {}};
  hmat_assemble_context_t a;
  hmat_assemble_context_init(&a);
  a.compression = hmat_create_compression_aca_plus(tolerance_);
  a.prepare = prepare;
  a.block_compute = compute;
  a.user_context = &context;
  a.progress = nullptr;  // the default prints a progress bar
  const int assembly = lib_->api.assemble_generic(lib_->matrix, &a);
  hmat_delete_compression(a.compression);
  if (!context.failure.empty()) throw Error("H-LU (hmat-oss): the matrix's entries: " + context.failure);
  if (assembly) throw Error("H-LU (hmat-oss): assembly failed");
  factorised_ = false;
}

Eigen::MatrixXcd HierarchicalLu::multiply(const Eigen::MatrixXcd& x) const {
  SEABEM_REQUIRE(lib_->matrix != nullptr && !factorised_, "H-LU: multiply between assemble and factorise");
  Eigen::MatrixXcd in = x, y(x.rows(), x.cols());  // gemv permutes its vectors in place (and back)
  cplx one = 1, zero = 0;
  if (lib_->api.gemv('N', &one, lib_->matrix, in.data(), &zero, y.data(), static_cast<int>(x.cols())))
    throw Error("H-LU (hmat-oss): product failed");
  return y;
}

void HierarchicalLu::factorise() {
  SEABEM_REQUIRE(lib_->matrix != nullptr && !factorised_, "H-LU: factorise before assemble, or twice");
  hmat_factorization_context_t f;
  hmat_factorization_context_init(&f);
  f.factorization = hmat_factorization_lu;
  f.progress = nullptr;
  if (lib_->api.factorize_generic(lib_->matrix, &f)) throw Error("H-LU (hmat-oss): factorisation failed");
  factorised_ = true;
}

void HierarchicalLu::solve(Eigen::MatrixXcd& b) const {
  SEABEM_REQUIRE(factorised_, "H-LU: solve before factorise");
  SEABEM_REQUIRE(b.rows() == static_cast<Eigen::Index>(order_.size()), "H-LU: the right-hand side has the wrong size");
  if (b.cols() == 0) return;
  if (lib_->api.solve_systems(lib_->matrix, b.data(), static_cast<int>(b.cols())))
    throw Error("H-LU (hmat-oss): solve failed");
}

double HierarchicalLu::bytes() const {
  if (!lib_->matrix) return 0;
  hmat_info_t info{};
  lib_->api.get_info(lib_->matrix, &info);
  return 16.0 * static_cast<double>(info.compressed_size);
}

}  // namespace seabem::solver
