#pragma once
// One stage of DESIGN.md's data flow: the output of a pure function of a key (the stage's
// inputs, compared with ==), kept until the key changes. Every rebuild gets the next version, so
// later stages and the live session can tell "the same output" from "an equal-looking new one"
// by a number. A build that throws leaves the stage as it was.
#include <cstdint>
#include <memory>
#include <optional>

namespace glow {

template <class Key, class Value>
class Stage {
 public:
  // The output for `key`: the kept one when the key is unchanged, else build() (which returns a
  // std::shared_ptr<const Value>, possibly null) and a new version.
  template <class Build>
  std::shared_ptr<const Value> get(const Key& key, Build&& build) {
    if (!key_ || !(*key_ == key)) {
      std::shared_ptr<const Value> value = build();
      value_ = std::move(value);
      key_ = key;
      ++version_;
    }
    return value_;
  }
  uint64_t version() const { return version_; }  // also how many times it has been built
  const std::shared_ptr<const Value>& value() const { return value_; }

 private:
  std::optional<Key> key_;
  std::shared_ptr<const Value> value_;
  uint64_t version_ = 0;
};

}  // namespace glow
