#pragma once
// A small entity system: entities are generation-checked handles, components live in
// dense pools indexed through a sparse table. Systems are free functions over pools.

#include <cassert>
#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

namespace edi::engine {

struct Entity {
  static constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();
  std::uint32_t index = kNone;
  std::uint32_t generation = 0;

  [[nodiscard]] bool valid() const { return index != kNone; }
  friend bool operator==(Entity, Entity) = default;
  /// Packs the handle into an integer (Box2D user data).
  [[nodiscard]] std::uint64_t packed() const { return (std::uint64_t{generation} << 32) | index; }
  [[nodiscard]] static Entity unpack(std::uint64_t v) {
    return {static_cast<std::uint32_t>(v & 0xffffffffu), static_cast<std::uint32_t>(v >> 32)};
  }
};

/// Dense storage of one component type, keyed by entity.
template <class T>
class Pool {
public:
  T& add(Entity e, T value) {
    assert(e.valid() && "adding a component to a null entity");
    if (e.index >= sparse_.size()) sparse_.resize(e.index + 1, kAbsent);
    assert(sparse_[e.index] == kAbsent && "entity already has this component");
    sparse_[e.index] = static_cast<std::uint32_t>(dense_.size());
    dense_.push_back(std::move(value));
    owners_.push_back(e);
    return dense_.back();
  }
  [[nodiscard]] bool has(Entity e) const {
    return e.index < sparse_.size() && sparse_[e.index] != kAbsent && owners_[sparse_[e.index]] == e;
  }
  [[nodiscard]] T& get(Entity e) {
    assert(has(e) && "entity lacks this component");
    return dense_[sparse_[e.index]];
  }
  [[nodiscard]] const T& get(Entity e) const {
    assert(has(e) && "entity lacks this component");
    return dense_[sparse_[e.index]];
  }
  [[nodiscard]] T* find(Entity e) { return has(e) ? &dense_[sparse_[e.index]] : nullptr; }
  [[nodiscard]] const T* find(Entity e) const { return has(e) ? &dense_[sparse_[e.index]] : nullptr; }

  [[nodiscard]] std::size_t size() const { return dense_.size(); }
  [[nodiscard]] Entity owner(std::size_t i) const { return owners_[i]; }
  [[nodiscard]] T& at(std::size_t i) { return dense_[i]; }
  [[nodiscard]] const T& at(std::size_t i) const { return dense_[i]; }
  auto begin() { return dense_.begin(); }
  auto end() { return dense_.end(); }
  auto begin() const { return dense_.begin(); }
  auto end() const { return dense_.end(); }

private:
  static constexpr std::uint32_t kAbsent = std::numeric_limits<std::uint32_t>::max();
  std::vector<T> dense_;
  std::vector<Entity> owners_;
  std::vector<std::uint32_t> sparse_;
};

/// Hands out entity handles. Entities are never destroyed during an episode today, but the
/// generation makes a stale handle detectable once they are.
class EntityRegistry {
public:
  Entity create() {
    generations_.push_back(0);
    return {static_cast<std::uint32_t>(generations_.size() - 1), 0};
  }
  [[nodiscard]] bool alive(Entity e) const {
    return e.index < generations_.size() && generations_[e.index] == e.generation;
  }
  [[nodiscard]] std::size_t count() const { return generations_.size(); }

private:
  std::vector<std::uint32_t> generations_;
};

}  // namespace edi::engine
