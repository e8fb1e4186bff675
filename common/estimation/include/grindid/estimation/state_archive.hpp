// How every part of an estimator that holds state lists its fields, once, for saving, checking
// and restoring (estimator_state.hpp). The part defines a static template
//   template <class Self, class Archive> static void visit_state(Self& self, Archive& a);
// that calls a("name", self.field) for a double, bool, std::uint64_t or fixed-size Eigen matrix
// and a.part("name", self.member) for a member that has its own visit_state. The same list
// saves (StateSaver, Self const), checks (StateLoader over a const Self) and restores
// (StateLoader over a mutable Self), so a field cannot be saved and forgotten on restore.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <string>
#include <type_traits>
#include <vector>

#include "grindid/estimation/estimator_state.hpp"

namespace grindid::estimation {
namespace state_detail {

// Largest integer every double represents exactly.
constexpr double kExactIntegerLimit = 9007199254740992.0;  // 2^53

// "P[0,1]" (a matrix) or "x[1]" (a vector).
inline std::string element_name(const char* name, int row, int col, int cols) {
  return std::string(name) + "[" + std::to_string(row) +
         (cols > 1 ? "," + std::to_string(col) : std::string()) + "]";
}

// Scoped name prefix ("detector.up.").
class Prefix {
 public:
  std::string name(const char* field) const { return prefix_ + field; }
  template <class Body>
  void within(const char* part, Body&& body) {
    const std::size_t size = prefix_.size();
    prefix_ += part;
    prefix_ += '.';
    body();
    prefix_.resize(size);
  }

 private:
  std::string prefix_;
};

}  // namespace state_detail

class StateSaver {
 public:
  explicit StateSaver(std::vector<EstimatorState::Entry>& out) : out_(out) {}

  void operator()(const char* name, double value) { out_.push_back({prefix_.name(name), value}); }
  void operator()(const char* name, bool value) { (*this)(name, value ? 1.0 : 0.0); }
  void operator()(const char* name, std::uint64_t value) {
    if (static_cast<double>(value) > state_detail::kExactIntegerLimit) {
      throw std::overflow_error("estimator state: " + prefix_.name(name) +
                                " is too large to be saved exactly");
    }
    (*this)(name, static_cast<double>(value));
  }
  template <int R, int C>
  void operator()(const char* name, const Eigen::Matrix<double, R, C>& m) {
    for (int i = 0; i < R; ++i) {
      for (int j = 0; j < C; ++j) {
        (*this)(state_detail::element_name(name, i, j, C).c_str(), m(i, j));
      }
    }
  }
  template <class Part>
  void part(const char* name, const Part& member) {
    prefix_.within(name, [&] { Part::visit_state(member, *this); });
  }

 private:
  std::vector<EstimatorState::Entry>& out_;
  state_detail::Prefix prefix_;
};

// Reads the entries back in order. Over a const object it only checks (names in order, integer
// and flag values valid); over a mutable one it also writes. Throws StateMismatch.
class StateLoader {
 public:
  explicit StateLoader(const std::vector<EstimatorState::Entry>& in) : in_(in) {}

  template <class T>
  void operator()(const char* name, T& field) {
    using Plain = std::remove_const_t<T>;
    if constexpr (std::is_same_v<Plain, double>) {
      assign(field, next(name));
    } else if constexpr (std::is_same_v<Plain, bool>) {
      const double v = next(name);
      if (v != 0.0 && v != 1.0) fail(name, "is not 0 or 1");
      assign(field, v == 1.0);
    } else if constexpr (std::is_same_v<Plain, std::uint64_t>) {
      const double v = next(name);
      if (!(v >= 0.0 && v <= state_detail::kExactIntegerLimit) ||
          v != static_cast<double>(static_cast<std::uint64_t>(v))) {
        fail(name, "is not a non-negative integer");
      }
      assign(field, static_cast<std::uint64_t>(v));
    } else {
      matrix(name, field);
    }
  }
  template <class Part>
  void part(const char* name, Part& member) {
    prefix_.within(name, [&] { std::remove_const_t<Part>::visit_state(member, *this); });
  }

  // Throws unless every entry was read.
  void finish() const {
    if (position_ != in_.size()) {
      throw StateMismatch("estimator state: " + std::to_string(in_.size() - position_) +
                          " unexpected entr" + (in_.size() - position_ == 1 ? "y" : "ies") +
                          " after the last one this estimator has, starting with '" +
                          in_[position_].name + "'");
    }
  }

 private:
  template <class T, class V>
  static void assign(T& field, V value) {
    if constexpr (!std::is_const_v<T>) field = value;
  }

  template <class M>
  void matrix(const char* name, M& m) {
    for (int i = 0; i < m.rows(); ++i) {
      for (int j = 0; j < m.cols(); ++j) {
        const double v = next(state_detail::element_name(name, i, j, m.cols()).c_str());
        if constexpr (!std::is_const_v<M>) m(i, j) = v;
      }
    }
  }

  double next(const char* field) {
    const std::string expected = prefix_.name(field);
    if (position_ >= in_.size()) {
      throw StateMismatch("estimator state: ends before '" + expected + "' (" +
                          std::to_string(in_.size()) + " entries)");
    }
    const EstimatorState::Entry& entry = in_[position_];
    if (entry.name != expected) {
      throw StateMismatch("estimator state: entry " + std::to_string(position_) + " is '" +
                          entry.name + "', this estimator expects '" + expected + "'");
    }
    ++position_;
    return entry.value;
  }

  [[noreturn]] void fail(const char* field, const char* why) const {
    throw StateMismatch("estimator state: " + prefix_.name(field) + " " + why);
  }

  const std::vector<EstimatorState::Entry>& in_;
  std::size_t position_ = 0;
  state_detail::Prefix prefix_;
};

}  // namespace grindid::estimation
