#pragma once
// One stage of DESIGN.md's data flow: the output of a pure function of a key (the stage's
// inputs, compared with ==), kept until the key changes. Every build gets the next version, so
// later stages and the live session can tell "the same output" from "an equal-looking new one"
// by a number. A build that throws leaves the stage as it was. A stage may remember its last
// `History` outputs: going back to earlier inputs (an undo, the next camera of a wedge) then
// returns the output built for them, with the version it had.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

namespace glow {

template <class Key, class Value, size_t History = 1>
class Stage {
  static_assert(History >= 1);

 public:
  // The output for `key`: a remembered one when the key is among the remembered keys, else
  // build() (which returns a std::shared_ptr<const Value>, possibly null) with a new version.
  template <class Build>
  std::shared_ptr<const Value> get(const Key& key, Build&& build) {
    auto kept = std::find_if(entries_.begin(), entries_.end(), [&](const Entry& e) { return e.key == key; });
    if (kept == entries_.end()) {
      std::shared_ptr<const Value> value = build();
      if (entries_.size() == History) entries_.pop_back();
      entries_.insert(entries_.begin(), Entry{key, std::move(value), ++builds_});
    } else {
      std::rotate(entries_.begin(), kept, kept + 1);  // the most recent first
    }
    return entries_.front().value;
  }
  // The current output's version (0 before the first build).
  uint64_t version() const { return entries_.empty() ? 0 : entries_.front().version; }
  uint64_t builds() const { return builds_; }  // how many times it has been built
  std::shared_ptr<const Value> value() const { return entries_.empty() ? nullptr : entries_.front().value; }

 private:
  struct Entry {
    Key key;
    std::shared_ptr<const Value> value;
    uint64_t version = 0;
  };
  std::vector<Entry> entries_;  // the most recent first
  uint64_t builds_ = 0;
};

}  // namespace glow
