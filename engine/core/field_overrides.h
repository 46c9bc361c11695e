#pragma once
// Field-wise overrides of a settings struct (a mesh's discharge override of the scene's): a
// struct with one std::optional per field of the settings, in the same order, listed by its own
// `visitFields(v)` as `v(optionalField)` (nested settings as their own override struct, mapped by
// OverridesOf). Keys, ranges and meanings stay in the settings' one field list (field_visitors.h);
// zipFields pairs the two lists by position and checks at every position that the types agree,
// so an override that falls out of step with its settings fails loudly, never silently.
#include <optional>
#include <stdexcept>
#include <string>
#include <typeindex>
#include <vector>

#include "core/field_visitors.h"

namespace glow {

// The override struct of a nested settings struct: specialise with `using type = ...;`.
template <class Settings>
struct OverridesOf;

namespace detail {

struct FieldSlot {
  void* address;
  std::type_index type;
};

template <class Overrides>
std::vector<FieldSlot> overrideSlots(Overrides& overrides) {
  std::vector<FieldSlot> slots;
  overrides.visitFields([&](auto& slot) { slots.push_back({&slot, std::type_index(typeid(slot))}); });
  return slots;
}

// Calls f(key, settingsField, overrideSlot, range-or-choices..., doc) for every field, in order.
template <class F>
struct ZipVisitor {
  std::vector<FieldSlot>& slots;
  F& f;
  const char* owner;
  size_t next = 0;

  template <class Slot>
  Slot& slot(const char* key) {
    if (next >= slots.size() || slots[next].type != std::type_index(typeid(Slot)))
      throw std::logic_error(std::string(owner) + ": the override list does not mirror the settings at key \"" + key + "\"");
    return *static_cast<Slot*>(slots[next++].address);
  }
  template <class T, class... Rest>
  void operator()(const char* k, T& field, Rest&&... rest) {
    if constexpr (HasFields<T>) f(k, field, slot<typename OverridesOf<T>::type>(k), rest...);
    else f(k, field, slot<std::optional<T>>(k), rest...);
  }
};

}  // namespace detail

// f(key, field, slot, rest...): slot is std::optional<FieldType>&, or the nested override struct
// for a nested settings struct; rest is what the settings' visitFields passes after the field
// (Range or Choices, then the doc). Throws std::logic_error when the two lists differ.
template <class Settings, class Overrides, class F>
void zipFields(Settings& settings, Overrides& overrides, F&& f, const char* owner = "overrides") {
  std::vector<detail::FieldSlot> slots = detail::overrideSlots(overrides);
  detail::ZipVisitor<F> visitor{slots, f, owner};
  settings.visitFields(visitor);
  if (visitor.next != slots.size())
    throw std::logic_error(std::string(owner) + ": the override list has more fields than the settings");
}

// `base` with every set field of `overrides` applied.
template <class Settings, class Overrides>
Settings applyOverrides(Settings base, const Overrides& overrides) {
  Overrides copy = overrides;
  zipFields(base, copy, [](const char*, auto& field, auto& slot, auto&&...) {
    if constexpr (HasFields<std::decay_t<decltype(field)>>) field = applyOverrides(field, slot);
    else if (slot) field = *slot;
  });
  return base;
}

// The fields in which `value` differs from `base`.
template <class Overrides, class Settings>
Overrides overridesBetween(const Settings& value, const Settings& base) {
  Overrides out;
  Settings v = value, b = base;
  std::vector<const void*> baseFields;  // b's fields in visit order, to pair with v's
  b.visitFields([&](const char*, auto& field, auto&&...) { baseFields.push_back(&field); });
  size_t i = 0;
  zipFields(v, out, [&](const char*, auto& field, auto& slot, auto&&...) {
    using T = std::decay_t<decltype(field)>;
    const T& other = *static_cast<const T*>(baseFields[i++]);
    if constexpr (HasFields<T>) slot = overridesBetween<std::decay_t<decltype(slot)>>(field, other);
    else if (!(field == other)) slot = field;
  });
  return out;
}

// True when no field (nested ones included) is set.
template <class Settings, class Overrides>
bool noOverrides(const Overrides& overrides) {
  Settings s;
  Overrides copy = overrides;
  bool none = true;
  zipFields(s, copy, [&](const char*, auto& field, auto& slot, auto&&...) {
    using T = std::decay_t<decltype(field)>;
    if constexpr (HasFields<T>) none = none && noOverrides<T>(slot);
    else none = none && !slot.has_value();
  });
  return none;
}

// Sets the fields whose keys `reader`'s object holds, their values taken from `resolved`: the
// settings read (and validated) from that same object on top of the base.
template <class Settings, class Overrides>
void recordPresentFields(ObjectReader& reader, const Settings& resolved, Overrides& overrides) {
  Settings copy = resolved;
  zipFields(copy, overrides, [&](const char* key, auto& field, auto& slot, auto&&...) {
    if (!reader.has(key)) return;
    if constexpr (HasFields<std::decay_t<decltype(field)>>) {
      ObjectReader sub = reader.object(key);
      recordPresentFields(sub, field, slot);
    } else {
      slot = field;
    }
  });
}

// Writes the set fields as JSON through the settings' own FieldWriter (nested overrides as
// objects, left out when empty).
template <class Settings, class Overrides>
void writeOverrides(const Overrides& overrides, Json& out) {
  Settings s;
  Overrides copy = overrides;
  zipFields(s, copy, [&](const char* key, auto& field, auto& slot, auto&&... rest) {
    using T = std::decay_t<decltype(field)>;
    if constexpr (HasFields<T>) {
      if (noOverrides<T>(slot)) return;
      Json sub = Json::object();
      writeOverrides<T>(slot, sub);
      out[key] = sub;
    } else if (slot) {
      FieldWriter writer{out};
      writer(key, *slot, rest...);
    }
  });
}

}  // namespace glow
