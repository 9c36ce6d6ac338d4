#include "io/import/apdm_h5.h"

#include <hdf5.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <numbers>
#include <optional>

#include "io/io_error.h"
#include "io/units.h"

namespace stepfis::io {

namespace {


// An HDF5 id closed when it goes out of scope.
class Handle {
 public:
  Handle(hid_t id, herr_t (*close)(hid_t)) : id_(id), close_(close) {}
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  ~Handle() {
    if (id_ >= 0) close_(id_);
  }
  [[nodiscard]] hid_t get() const { return id_; }
  [[nodiscard]] bool ok() const { return id_ >= 0; }

 private:
  hid_t id_;
  herr_t (*close_)(hid_t);
};

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

std::string trimNul(std::string s) {
  while (!s.empty() && (s.back() == '\0' || s.back() == ' ')) s.pop_back();
  return s;
}

bool linkExists(hid_t loc, const std::string& path) {
  // Each component must exist before the next is asked for.
  std::size_t pos = 0;
  while (true) {
    pos = path.find('/', pos + 1);
    const std::string part = path.substr(0, pos);
    if (H5Lexists(loc, part.c_str(), H5P_DEFAULT) <= 0) return false;
    if (pos == std::string::npos) return true;
  }
}

// The strings of a string attribute (fixed or variable length, scalar or 1-D).
std::optional<std::vector<std::string>> readStringsAttr(hid_t obj, const char* name) {
  if (H5Aexists(obj, name) <= 0) return std::nullopt;
  Handle a(H5Aopen(obj, name, H5P_DEFAULT), H5Aclose);
  Handle type(H5Aget_type(a.get()), H5Tclose);
  if (H5Tget_class(type.get()) != H5T_STRING) return std::nullopt;
  Handle space(H5Aget_space(a.get()), H5Sclose);
  const hssize_t n = std::max<hssize_t>(1, H5Sget_simple_extent_npoints(space.get()));
  std::vector<std::string> out;
  if (H5Tis_variable_str(type.get()) > 0) {
    std::vector<char*> ptrs(static_cast<std::size_t>(n), nullptr);
    Handle mem(H5Tcopy(H5T_C_S1), H5Tclose);
    H5Tset_size(mem.get(), H5T_VARIABLE);
    if (H5Aread(a.get(), mem.get(), ptrs.data()) < 0) return std::nullopt;
    for (char* p : ptrs) out.push_back(p ? trimNul(p) : "");
    H5Dvlen_reclaim(mem.get(), space.get(), H5P_DEFAULT, ptrs.data());
  } else {
    const std::size_t size = H5Tget_size(type.get());
    std::vector<char> buf(size * static_cast<std::size_t>(n));
    if (H5Aread(a.get(), type.get(), buf.data()) < 0) return std::nullopt;
    for (hssize_t i = 0; i < n; ++i) out.push_back(trimNul(std::string(buf.data() + size * static_cast<std::size_t>(i), size)));
  }
  return out;
}

std::optional<double> readNumberAttr(hid_t obj, const char* name) {
  if (H5Aexists(obj, name) <= 0) return std::nullopt;
  Handle a(H5Aopen(obj, name, H5P_DEFAULT), H5Aclose);
  Handle type(H5Aget_type(a.get()), H5Tclose);
  const H5T_class_t c = H5Tget_class(type.get());
  if (c != H5T_INTEGER && c != H5T_FLOAT) return std::nullopt;
  double v = 0.0;
  if (H5Aread(a.get(), H5T_NATIVE_DOUBLE, &v) < 0) return std::nullopt;
  return v;
}

// A dataset read as doubles, with its shape.
struct Table {
  std::vector<double> values;
  std::size_t rows = 0, cols = 1;
};

Table readTable(hid_t file, const std::string& path, std::size_t wantCols, const std::string& fileName) {
  if (!linkExists(file, path)) throw IoError(fileName, 0, path, "dataset missing");
  Handle d(H5Dopen2(file, path.c_str(), H5P_DEFAULT), H5Dclose);
  if (!d.ok()) throw IoError(fileName, 0, path, "is not a dataset");
  Handle space(H5Dget_space(d.get()), H5Sclose);
  const int rank = H5Sget_simple_extent_ndims(space.get());
  hsize_t dims[2] = {0, 1};
  if (rank < 1 || rank > 2 || H5Sget_simple_extent_dims(space.get(), dims, nullptr) < 0)
    throw IoError(fileName, 0, path, "has " + std::to_string(rank) + " dimensions; expected " + (wantCols == 1 ? "1" : "2"));
  Table t;
  t.rows = dims[0];
  t.cols = rank == 2 ? dims[1] : 1;
  if (t.cols != wantCols)
    throw IoError(fileName, 0, path, "has " + std::to_string(t.cols) + " columns; expected " + std::to_string(wantCols) +
                                         " (N x " + std::to_string(wantCols) + ")");
  t.values.resize(t.rows * t.cols);
  if (!t.values.empty() && H5Dread(d.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, t.values.data()) < 0)
    throw IoError(fileName, 0, path, "cannot be read as numbers");
  return t;
}

// One sensor of the file: where its datasets are.
struct SensorEntry {
  std::string id, label;
  std::string accel, gyro, mag, time;  // dataset paths
  std::optional<double> rateHz;
};

std::vector<SensorEntry> listV5(hid_t file) {
  std::vector<SensorEntry> out;
  Handle g(H5Gopen2(file, "/Sensors", H5P_DEFAULT), H5Gclose);
  H5G_info_t info{};
  if (!g.ok() || H5Gget_info(g.get(), &info) < 0) return out;
  for (hsize_t i = 0; i < info.nlinks; ++i) {
    const ssize_t len = H5Lget_name_by_idx(g.get(), ".", H5_INDEX_NAME, H5_ITER_INC, i, nullptr, 0, H5P_DEFAULT);
    if (len <= 0) continue;
    std::string name(static_cast<std::size_t>(len) + 1, '\0');
    H5Lget_name_by_idx(g.get(), ".", H5_INDEX_NAME, H5_ITER_INC, i, name.data(), name.size(), H5P_DEFAULT);
    name.resize(static_cast<std::size_t>(len));
    const std::string base = "/Sensors/" + name;
    SensorEntry e{name, "", base + "/Accelerometer", base + "/Gyroscope", base + "/Magnetometer", base + "/Time", std::nullopt};
    const std::string conf = base + "/Configuration";
    if (linkExists(file, conf)) {
      Handle c(H5Oopen(file, conf.c_str(), H5P_DEFAULT), H5Oclose);
      if (auto l = readStringsAttr(c.get(), "Label 0"); l && !l->empty()) e.label = l->front();
      e.rateHz = readNumberAttr(c.get(), "Sample Rate");
    }
    out.push_back(e);
  }
  return out;
}

std::vector<SensorEntry> listOld(hid_t file, const std::string& fileName) {
  Handle root(H5Oopen(file, "/", H5P_DEFAULT), H5Oclose);
  const auto ids = readStringsAttr(root.get(), "CaseIdList");
  if (!ids) return {};
  const auto labels = readStringsAttr(root.get(), "MonitorLabelList");
  if (labels && labels->size() != ids->size())
    throw IoError(fileName, 0, "MonitorLabelList", "has " + std::to_string(labels->size()) + " entries, CaseIdList " + std::to_string(ids->size()));
  std::vector<SensorEntry> out;
  for (std::size_t i = 0; i < ids->size(); ++i) {
    const std::string base = "/" + (*ids)[i];
    SensorEntry e{(*ids)[i], labels ? (*labels)[i] : "", base + "/Calibrated/Accelerometers", base + "/Calibrated/Gyroscopes",
                  base + "/Calibrated/Magnetometers", base + "/Time", std::nullopt};
    if (linkExists(file, base)) {
      Handle g(H5Oopen(file, base.c_str(), H5P_DEFAULT), H5Oclose);
      e.rateHz = readNumberAttr(g.get(), "SampleRate");
    }
    out.push_back(e);
  }
  return out;
}

std::string describe(const std::vector<SensorEntry>& sensors) {
  std::string s;
  for (const auto& e : sensors) s += (s.empty() ? "" : ", ") + e.id + " (" + (e.label.empty() ? "no label" : "\"" + e.label + "\"") + ")";
  return s;
}

const SensorEntry& chooseSensor(const std::vector<SensorEntry>& sensors, const ImportOptions& options, const std::string& fileName) {
  if (options.deviceId) {
    const std::string want = lower(*options.deviceId);
    for (const auto& e : sensors)
      if (lower(e.id) == want || lower(e.label) == want) return e;
    throw IoError(fileName, 0, "", "no sensor with id or label \"" + *options.deviceId + "\"; the file has " + describe(sensors));
  }
  const SensorEntry* found = nullptr;
  for (const auto& e : sensors) {
    const std::string l = lower(e.label);
    if (l.find("lumbar") != std::string::npos || l.find("lower back") != std::string::npos) {
      if (found) throw IoError(fileName, 0, "", "two sensors are labelled lumbar/lower back: " + describe(sensors) + "; choose one with --device");
      found = &e;
    }
  }
  if (found) return *found;
  if (sensors.size() == 1) return sensors.front();
  throw IoError(fileName, 0, "", "no sensor labelled lumbar or lower back; choose one with --device ID or LABEL: " + describe(sensors));
}

}  // namespace

Recording readApdmH5(const std::filesystem::path& path, const ImportOptions& options) {
  const std::string fileName = path.string();
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);  // errors are reported here, not printed by the library
  if (!std::filesystem::exists(path)) throw IoError(fileName, 0, "", "no such file");
  if (H5Fis_hdf5(fileName.c_str()) <= 0) throw IoError(fileName, 0, "", "not an HDF5 file (or truncated)");
  Handle file(H5Fopen(fileName.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
  if (!file.ok()) throw IoError(fileName, 0, "", "cannot open the HDF5 file (truncated or damaged?)");

  const bool v5 = linkExists(file.get(), "/Sensors");
  const std::vector<SensorEntry> sensors = v5 ? listV5(file.get()) : listOld(file.get(), fileName);
  if (sensors.empty())
    throw IoError(fileName, 0, "", "no APDM sensors: neither a /Sensors group (format 5) nor a CaseIdList attribute (older format)");
  const SensorEntry& s = chooseSensor(sensors, options, fileName);

  const Table acc = readTable(file.get(), s.accel, 3, fileName);
  const Table gyr = readTable(file.get(), s.gyro, 3, fileName);
  const Table time = readTable(file.get(), s.time, 1, fileName);
  if (gyr.rows != acc.rows || time.rows != acc.rows)
    throw IoError(fileName, 0, s.id, "datasets differ in length: accelerometer " + std::to_string(acc.rows) + ", gyroscope " +
                                         std::to_string(gyr.rows) + ", time " + std::to_string(time.rows));
  if (acc.rows < 2) throw IoError(fileName, 0, s.accel, "fewer than 2 samples");

  Recording rec;
  rec.csvPath = path;
  rec.info.kind = RecordingKind::Free;
  rec.samples.resize(acc.rows);
  const double t0us = time.values.front();
  for (std::size_t k = 0; k < acc.rows; ++k) {
    auto& smp = rec.samples[k];
    smp.t = options.rateHz ? static_cast<double>(k) / *options.rateHz : (time.values[k] - t0us) * 1e-6;
    for (std::size_t i = 0; i < 3; ++i) {
      smp.accel[i] = acc.values[3 * k + i] / signal::kStandardGravity;
      smp.gyro[i] = gyr.values[3 * k + i] * kDegPerRad;
    }
    if (k > 0 && !(smp.t > rec.samples[k - 1].t))
      throw IoError(fileName, 0, s.time, "time does not increase at sample " + std::to_string(k));
  }
  if (linkExists(file.get(), s.mag)) {
    const Table mag = readTable(file.get(), s.mag, 3, fileName);
    if (mag.rows == acc.rows) {
      rec.hasMagnetometer = true;
      for (std::size_t k = 0; k < mag.rows; ++k) rec.magnetometer.push_back({mag.values[3 * k], mag.values[3 * k + 1], mag.values[3 * k + 2]});
    }
  }
  rec.info.sampleRateHz = options.rateHz ? options.rateHz : s.rateHz;
  rec.info.raw["imported_from"] = {
      {"vendor", "APDM Opal"},
      {"device_id", s.id},
      {"original_files", {path.filename().string()}},
      {"columns", {s.accel + " x", s.accel + " y", s.accel + " z", s.gyro + " x", s.gyro + " y", s.gyro + " z"}},
      {"sample_rate_hz", rec.info.sampleRateHz.value_or(0.0)},
      {"rate_from", options.rateHz ? "option" : (s.rateHz ? "header" : "timestamps")},
      {"layout", v5 ? "APDM HDF5 format 5 (/Sensors)" : "APDM HDF5 older format (CaseIdList, Calibrated)"},
  };
  if (!s.label.empty()) rec.info.raw["imported_from"]["label"] = s.label;
  rec.info.raw["start_time_unix_s"] = t0us * 1e-6;
  rec.info.source = "APDM Opal " + s.id + (s.label.empty() ? "" : " (" + s.label + ")") + ", file " + path.filename().string();
  if (!options.deviceId && lower(s.label).find("lumbar") == std::string::npos && lower(s.label).find("lower back") == std::string::npos)
    rec.warnings.push_back({fileName, "the only sensor, " + s.id + " (\"" + s.label + "\"), is not labelled lumbar/lower back; read anyway"});
  return rec;
}

}  // namespace stepfis::io
