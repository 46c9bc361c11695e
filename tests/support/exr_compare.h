#pragma once
// Bit-for-bit comparison of two EXRs channel by channel (by name, whatever the file order).
#include <OpenImageIO/imageio.h>

#include <cstring>
#include <map>
#include <string>
#include <vector>

namespace glow::test {

struct ExrChannels {
  int width = 0, height = 0;
  std::map<std::string, std::vector<float>> channels;
};

inline ExrChannels readChannels(const std::string& path) {
  ExrChannels out;
  auto in = OIIO::ImageInput::open(path);
  if (!in) return out;
  const OIIO::ImageSpec& spec = in->spec();
  out.width = spec.width;
  out.height = spec.height;
  std::vector<float> data(static_cast<size_t>(spec.width) * spec.height * spec.nchannels);
  in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, data.data());
  for (int c = 0; c < spec.nchannels; ++c) {
    std::vector<float>& v = out.channels[spec.channelnames[c]];
    for (size_t i = 0; i < data.size() / spec.nchannels; ++i) v.push_back(data[i * spec.nchannels + c]);
  }
  return out;
}

// "" when every channel of `a` and `b` holds the same bits, else what differs.
inline std::string channelDifference(const std::string& a, const std::string& b) {
  const ExrChannels x = readChannels(a), y = readChannels(b);
  if (x.channels.empty()) return "cannot read " + a;
  if (x.width != y.width || x.height != y.height) return "sizes differ";
  std::string diff;
  for (const auto& [name, values] : x.channels) {
    const auto it = y.channels.find(name);
    if (it == y.channels.end()) {
      diff += " " + name + " missing from " + b + ";";
    } else if (values.size() != it->second.size() ||
               std::memcmp(values.data(), it->second.data(), values.size() * sizeof(float)) != 0) {
      size_t i = 0;
      while (i < values.size() && std::memcmp(&values[i], &it->second[i], sizeof(float)) == 0) ++i;
      diff += " " + name + " differs first at pixel " + std::to_string(i) + ";";
    }
  }
  if (x.channels.size() != y.channels.size()) diff += " channel counts differ;";
  return diff;
}

}  // namespace glow::test
