#pragma once
// Internal to synth: plain values written to and read back from bytes in this machine's
// layout, for what the search's processes pass each other (round_record.cpp,
// round_store.cpp); only the same build reads them. A read past the end throws
// std::runtime_error with the reader's message.
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

namespace modsynth::synth {

class ByteWriter {
 public:
  template <typename T>
  void put(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    out_.append(reinterpret_cast<const char*>(&v), sizeof v);
  }
  void put(const std::vector<double>& v) {
    put(static_cast<std::uint32_t>(v.size()));
    if (!v.empty()) out_.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(double));
  }
  /// Its size, then its bytes.
  void putBytes(std::string_view bytes) {
    put(static_cast<std::uint64_t>(bytes.size()));
    out_.append(bytes);
  }
  std::string take() { return std::move(out_); }

 private:
  std::string out_;
};

class ByteReader {
 public:
  ByteReader(std::string_view in, std::string cut_short) : in_(in), cut_short_(std::move(cut_short)) {}
  template <typename T>
  T get() {
    static_assert(std::is_trivially_copyable_v<T>);
    T v;
    need(sizeof v);
    std::memcpy(&v, in_.data() + at_, sizeof v);
    at_ += sizeof v;
    return v;
  }
  std::vector<double> doubles() {
    const auto n = get<std::uint32_t>();
    need(std::size_t(n) * sizeof(double));
    std::vector<double> v(n);
    if (n > 0) std::memcpy(v.data(), in_.data() + at_, n * sizeof(double));
    at_ += n * sizeof(double);
    return v;
  }
  /// What putBytes wrote.
  std::string_view bytes() {
    const auto n = get<std::uint64_t>();
    need(n);
    const std::string_view out = in_.substr(at_, n);
    at_ += n;
    return out;
  }
  bool done() const { return at_ == in_.size(); }

 private:
  void need(std::size_t n) const {
    if (in_.size() - at_ < n) throw std::runtime_error(cut_short_);
  }
  std::string_view in_;
  std::string cut_short_;
  std::size_t at_ = 0;
};

}  // namespace modsynth::synth
