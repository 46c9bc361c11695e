#pragma once
// Bounds-checked reading of a binary mesh format (binary PLY, binary STL, OM) from the file's
// bytes: every read checks what is left first, so a count or an offset in a damaged file can
// only ever end in "name: byte N: what", never a read past the end.
#include <bit>
#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>

#include "core/error.h"
#include "core/utf8.h"

namespace glow {

class ByteReader {
 public:
  ByteReader(std::string_view data, const std::string& name, bool bigEndian = false)
      : data_(data), name_(name), bigEndian_(bigEndian) {}

  size_t offset() const { return pos_; }
  size_t remaining() const { return data_.size() - pos_; }
  bool atEnd() const { return pos_ >= data_.size(); }

  template <class T>
  T read(const char* what) {
    static_assert(std::is_trivially_copyable_v<T>);
    need(sizeof(T), what);
    T value;
    std::memcpy(&value, data_.data() + pos_, sizeof(T));
    pos_ += sizeof(T);
    if (bigEndian_ != (std::endian::native == std::endian::big)) value = swapped(value);
    return value;
  }
  std::string_view bytes(size_t n, const char* what) {
    need(n, what);
    const std::string_view out = data_.substr(pos_, n);
    pos_ += n;
    return out;
  }
  void skip(uint64_t n, const char* what) {
    need(n, what);
    pos_ += static_cast<size_t>(n);
  }
  void need(uint64_t n, const char* what) const {
    if (n > remaining())
      fail(std::string("the file ends inside ") + what + " (" + std::to_string(n) + " bytes needed, " +
           std::to_string(remaining()) + " left)");
  }
  [[noreturn]] void fail(const std::string& what) const {
    throw GlowError(escapeInvalidUtf8(name_) + ": byte " + std::to_string(pos_) + ": " + what);
  }

 private:
  template <class T>
  static T swapped(T value) {
    unsigned char b[sizeof(T)];
    std::memcpy(b, &value, sizeof(T));
    for (size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(b[i], b[sizeof(T) - 1 - i]);
    std::memcpy(&value, b, sizeof(T));
    return value;
  }

  std::string_view data_;
  std::string name_;
  bool bigEndian_;
  size_t pos_ = 0;
};

}  // namespace glow
