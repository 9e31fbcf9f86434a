#pragma once
// A run's restartable state as named arrays on the host: the solvers save
// into it and restore from it (core/archive_views.hpp for Views);
// io/checkpoint writes it to HDF5 and back.
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace poresph {

// A checkpoint that does not fit the run restarted from it.
struct ArchiveError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct Archive {
  std::map<std::string, std::vector<double>> reals;
  std::map<std::string, std::vector<long long>> integers;
  std::map<std::string, std::string> texts;

  void put(const std::string& name, double v) { reals[name] = {v}; }
  void put(const std::string& name, long long v) { integers[name] = {v}; }
  double real(const std::string& name) const { return one(at(reals, name), name); }
  long long integer(const std::string& name) const { return one(at(integers, name), name); }
  const std::string& text(const std::string& name) const { return at(texts, name); }
  const std::vector<double>& real_array(const std::string& name) const { return at(reals, name); }
  const std::vector<long long>& integer_array(const std::string& name) const { return at(integers, name); }

 private:
  template <class T>
  static T one(const std::vector<T>& v, const std::string& name) {
    if (v.size() != 1) throw ArchiveError("'" + name + "' is malformed");
    return v[0];
  }
  template <class M>
  static const typename M::mapped_type& at(const M& m, const std::string& name) {
    const auto it = m.find(name);
    if (it == m.end()) throw ArchiveError("'" + name + "' is missing");
    return it->second;
  }
};

}  // namespace poresph
