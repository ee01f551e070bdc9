// A table of kinds by name, each with the factory that makes one (the probes and the truths of
// scene cases): the one lookup by name and the one list of names, in the table's order.
#pragma once

#include <functional>
#include <initializer_list>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace demkit::cases {

template <class Product, class... Args> class Registry {
public:
  using Factory = std::function<std::unique_ptr<Product>(Args...)>;

  Registry(std::initializer_list<std::pair<std::string, Factory>> rows) : rows_(rows) {}

  // The factory of `kind`, or nullptr when the table has no such kind.
  const Factory* find(const std::string& kind) const {
    for (const auto& [name, make] : rows_)
      if (name == kind) return &make;
    return nullptr;
  }

  std::vector<std::string> kinds() const {
    std::vector<std::string> out;
    for (const auto& row : rows_)
      out.push_back(row.first);
    return out;
  }

private:
  std::vector<std::pair<std::string, Factory>> rows_;
};

}  // namespace demkit::cases
