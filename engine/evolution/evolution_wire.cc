#include "engine/evolution/evolution_wire.h"

#include <cstring>
#include <stdexcept>
#include <type_traits>

namespace animat {
namespace {

class Writer {
 public:
  template <typename T>
  void put(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    out.append(reinterpret_cast<const char*>(&v), sizeof(T));
  }
  void put(const std::string& s) {
    put(static_cast<std::uint64_t>(s.size()));
    out += s;
  }
  void put(const Individual& ind) {
    put(static_cast<std::uint64_t>(ind.genome.elements.size()));
    for (const Element& e : ind.genome.elements) {
      put(e.type);
      put(e.sign);
      put(e.role);
      put(e.coords);
    }
    const Evaluation& v = ind.eval;
    put(v.viable);
    put(v.reason);
    put(v.fitness);
    put(v.displacement);
    put(v.remaining);
    put(v.food_steps);
    put(v.cells);
    put(v.chambers);
    put(v.line);
    put(v.simulated_steps);
    put(ind.eval_seed);
  }
  std::string out;
};

class Reader {
 public:
  explicit Reader(const std::string& in) : in_(in) {}
  template <typename T>
  T get() {
    static_assert(std::is_trivially_copyable_v<T>);
    if (at_ + sizeof(T) > in_.size()) throw std::runtime_error("truncated task message");
    T v;
    std::memcpy(&v, in_.data() + at_, sizeof(T));
    at_ += sizeof(T);
    return v;
  }
  std::string text() {
    const auto n = get<std::uint64_t>();
    if (at_ + n > in_.size()) throw std::runtime_error("truncated task message");
    std::string s = in_.substr(at_, n);
    at_ += n;
    return s;
  }
  Individual individual() {
    Individual ind;
    ind.genome.elements.resize(get<std::uint64_t>());
    for (Element& e : ind.genome.elements) {
      e.type = get<ElementType>();
      e.sign = get<std::int8_t>();
      e.role = get<std::uint8_t>();
      e.coords = get<decltype(e.coords)>();
    }
    Evaluation& v = ind.eval;
    v.viable = get<bool>();
    v.reason = text();
    v.fitness = get<double>();
    v.displacement = get<double>();
    v.remaining = get<decltype(v.remaining)>();
    v.food_steps = get<decltype(v.food_steps)>();
    v.cells = get<int>();
    v.chambers = get<int>();
    v.line = get<bool>();
    v.simulated_steps = get<long long>();
    ind.eval_seed = get<std::uint64_t>();
    return ind;
  }

 private:
  const std::string& in_;
  std::size_t at_ = 0;
};

}  // namespace

std::string encode_batch(const TaskBatch& b) {
  Writer w;
  w.put(b.kind);
  w.put(b.generation);
  w.put(b.first);
  w.put(b.count);
  w.put(static_cast<std::uint64_t>(b.context.size()));
  for (const Individual& ind : b.context) w.put(ind);
  return w.out;
}

TaskBatch decode_batch(const std::string& bytes) {
  Reader r(bytes);
  TaskBatch b;
  b.kind = r.get<TaskKind>();
  b.generation = r.get<int>();
  b.first = r.get<int>();
  b.count = r.get<int>();
  b.context.resize(r.get<std::uint64_t>());
  for (Individual& ind : b.context) ind = r.individual();
  return b;
}

std::string encode_results(const std::vector<TaskResult>& results) {
  Writer w;
  w.put(static_cast<std::uint64_t>(results.size()));
  for (const TaskResult& t : results) {
    w.put(t.individual);
    w.put(t.evaluations);
    w.put(t.viable);
  }
  return w.out;
}

std::vector<TaskResult> decode_results(const std::string& bytes) {
  Reader r(bytes);
  std::vector<TaskResult> out(r.get<std::uint64_t>());
  for (TaskResult& t : out) {
    t.individual = r.individual();
    t.evaluations = r.get<long long>();
    t.viable = r.get<long long>();
  }
  return out;
}

}  // namespace animat
