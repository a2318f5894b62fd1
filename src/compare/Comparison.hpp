#pragma once
// Model values at the data points and the residuals data - model. The model comes from one bifurcation
// diagram: the branch points give alpha_critical, the labelled points at the data's alpha values give the
// equilibrium quantities, so every model value is a continuation point refined by shooting.
#include <optional>
#include <string>
#include <vector>

#include "compare/DataFile.hpp"
#include "continuation/BifurcationDiagram.hpp"

namespace helicoseir::compare {

struct Residual {
  DataPoint data;
  double model = 0.0;
  double residual = 0.0;                 // data - model, unit of the quantity
  std::optional<double> relative;        // residual / |model| (absent when the model value is 0)
  std::optional<double> in_uncertainty;  // residual / uncertainty (absent without uncertainty)
};

struct Comparison {
  continuation::BifurcationDiagram diagram;
  std::vector<Residual> residuals;  // in data order
};

// The diagram settings that cover the data read from the file `name`: modes 1 to the highest one, labels
// at the data's alpha values. InputError (naming the file and the line) when a mode does not exist at a
// row's alpha.
continuation::DiagramSettings settings_for(const std::vector<DataPoint>& data, const std::string& name);

// The data of the file `name` (named with the line in every message) against the model.
Comparison compare(const std::vector<DataPoint>& data, const std::string& name,
                   const continuation::DiagramProgress& progress = {});

// residuals.csv: line,source,mode,alpha,quantity,value,uncertainty,model,residual,relative_residual,
// residual_in_uncertainty (empty fields where a value does not apply).
std::string residuals_csv(const std::vector<Residual>& residuals);

}  // namespace helicoseir::compare
