#include "taskgrasp/compiler/system.h"

#include <stdexcept>

namespace taskgrasp::compiler {

double Equation::residual(const std::vector<double>& x) const {
  auto at = [&](int i) { return x[static_cast<std::size_t>(i)]; };
  switch (kind) {
    case Kind::kPolynomial: return poly.evaluate(x);
    case Kind::kSquare: return at(target) - at(a) * at(a);
    case Kind::kProduct: return at(target) - at(a) * at(b);
    case Kind::kBernstein: return at(target) - f.evaluate(a >= 0 ? at(a) : 0.0, b >= 0 ? at(b) : 0.0);
  }
  return 0.0;
}

int System::add_variable(const std::string& name, Interval range) {
  if (index_.count(name)) throw std::logic_error("duplicate variable '" + name + "'");
  const int i = static_cast<int>(variables.size());
  variables.push_back({name, range});
  index_.emplace(name, i);
  return i;
}

int System::index_of(const std::string& name) const {
  auto it = index_.find(name);
  return it == index_.end() ? -1 : it->second;
}

void System::reindex() {
  index_.clear();
  for (std::size_t i = 0; i < variables.size(); ++i) {
    if (!index_.emplace(variables[i].name, static_cast<int>(i)).second)
      throw std::logic_error("duplicate variable '" + variables[i].name + "'");
  }
}

std::map<std::string, int> System::family_counts() const {
  std::map<std::string, int> out;
  for (const auto& e : equations) ++out[e.tag.substr(0, e.tag.find('['))];
  return out;
}

}  // namespace taskgrasp::compiler
