#pragma once
// The values a sensor lets the scheduler set per measurement (for TDOA: the
// orientation of its baseline). A sensor declares them by name in
// SensorModel::settings(); a SensorSetting holds their values in that order.

#include <array>
#include <cassert>
#include <initializer_list>
#include <string>

namespace infosched {

// Declaration of one settable value.
struct SettingSpec {
  std::string name;   // e.g. "orientation_deg"
  std::string unit;   // e.g. "deg"
  double min = 0.0;   // inclusive
  double max = 0.0;   // inclusive
  double default_value = 0.0;
  std::string doc;
};

// Values of a sensor's settings, in the order the sensor declares them. Small
// and fixed-size: it is copied into every candidate action.
class SensorSetting {
 public:
  static constexpr int kMaxValues = 4;

  SensorSetting() = default;
  SensorSetting(std::initializer_list<double> values) {
    assert(values.size() <= kMaxValues);
    for (double v : values) values_[size_++] = v;
  }

  int size() const { return size_; }
  double operator[](int i) const {
    assert(i >= 0 && i < size_);
    return values_[i];
  }
  double& operator[](int i) {
    assert(i >= 0 && i < size_);
    return values_[i];
  }
  void push_back(double v) {
    assert(size_ < kMaxValues);
    values_[size_++] = v;
  }
  bool operator==(const SensorSetting& other) const {
    if (size_ != other.size_) return false;
    for (int i = 0; i < size_; ++i)
      if (values_[i] != other.values_[i]) return false;
    return true;
  }

 private:
  std::array<double, kMaxValues> values_{};
  int size_ = 0;
};

}  // namespace infosched
