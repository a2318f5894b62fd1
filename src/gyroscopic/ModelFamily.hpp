#pragma once
// The discretizations the analyses in space run on, each a family of two models of one kind: the plane's
// (the statics: the relative equilibria are planar) and the one in space (the gyroscopic spectrum about the
// planar equilibrium embedded at z = 0). The choice (lumped::ModelKind) is turned into a family in one place,
// with_model_family, so that the analyses are written once, as templates over the family.
#include <type_traits>
#include <utility>

#include "ancf/CableModel.hpp"
#include "ancf/EquilibriumStability.hpp"
#include "chain/ChainProperties.hpp"
#include "lumped/LumpedChainModel.hpp"
#include "lumped/ModelKind.hpp"

namespace helicoseir::gyroscopic {

template <template <int> class ModelOf>
struct ModelFamily {
  using Planar = ModelOf<2>;
  using Spatial = ModelOf<3>;
};
using AncfFamily = ModelFamily<ancf::CableModel>;
using LumpedFamily = ModelFamily<lumped::LumpedChainModel>;

// The model of the analysis options at alpha: the ANCF cable of ancf::make_model, or the lumped chain with
// `elements` beads (its constructor refuses a bending stiffness, which beads do not carry).
template <class Model>
Model make_family_model(double alpha, const ancf::AnalysisOptions& analysis) {
  if constexpr (std::is_same_v<Model, lumped::LumpedChainModel<Model::kDimension>>) {
    analysis.validate();
    return Model(chain::dimensionless_chain(alpha, analysis.axial_stiffness, analysis.bending_stiffness),
                 analysis.elements);
  } else {
    return ancf::make_model<Model::kDimension>(alpha, analysis);
  }
}

// f(the family of `kind`): both calls must return the same type.
template <class F>
decltype(auto) with_model_family(lumped::ModelKind kind, F&& f) {
  if (kind == lumped::ModelKind::Lumped) return std::forward<F>(f)(LumpedFamily{});
  return std::forward<F>(f)(AncfFamily{});
}

}  // namespace helicoseir::gyroscopic
