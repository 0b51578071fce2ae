// Overloaded{lambdas...}: one visitor from several lambdas, for std::visit over a variant (the
// obstacle shapes).
#pragma once

namespace apfstar {

template <class... F>
struct Overloaded : F... {
  using F::operator()...;
};
template <class... F>
Overloaded(F...) -> Overloaded<F...>;

}  // namespace apfstar
