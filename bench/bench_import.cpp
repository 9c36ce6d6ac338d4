// Import speed: a one-hour 100 Hz recording of each text format, written to
// /tmp/stepfis-bench-import/ (kept, so that `stepfis import` can be measured
// on the same files with /usr/bin/time -v), then read with readAnyRecording.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "io/import/read_any.h"

namespace fs = std::filesystem;
using namespace stepfis;

namespace {

constexpr int kRate = 100;
constexpr int kSamples = 3600 * kRate;  // one hour
const fs::path kDir = "/tmp/stepfis-bench-import";

// A walk-like signal: 1.8 Hz vertical bounce, sway, some turning; in m/s^2 and rad/s.
struct Sample {
  double t, a[3], g[3];
};
Sample sampleAt(int k) {
  const double t = static_cast<double>(k) / kRate, w = 2.0 * M_PI * 1.8 * t;
  return {t, {1.2 * std::sin(w), 0.6 * std::sin(w / 2.0), 9.80665 + 2.5 * std::cos(w)}, {0.3 * std::sin(w / 2.0), 0.2 * std::cos(w), 0.1 * std::sin(0.01 * t)}};
}

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6f", v);
  return buf;
}

void writeFile(const fs::path& p, const std::string& head, const auto& row) {
  fs::create_directories(p.parent_path());
  std::ofstream out(p, std::ios::binary);
  out << head;
  std::string line;
  for (int k = 0; k < kSamples; ++k) {
    line.clear();
    row(k, sampleAt(k), line);
    out << line;
  }
}

fs::path xsens() {
  const fs::path p = kDir / "xsens" / "MT_bench_000_00B40001.txt";
  writeFile(p, "// Start Time: Unknown\n// Update Rate: 100.0Hz\n// Firmware Version: 4.3.4\nPacketCounter\tSampleTimeFine\tAcc_X\tAcc_Y\tAcc_Z\tGyr_X\tGyr_Y\tGyr_Z\n",
            [](int k, const Sample& s, std::string& l) {
              l += std::to_string(k % 65536) + "\t";
              for (double v : s.a) l += "\t" + num(v);
              for (double v : s.g) l += "\t" + num(v);
              l += "\n";
            });
  return p;
}

fs::path dot() {
  const fs::path p = kDir / "dot" / "Waist.csv";
  writeFile(p, "sep=,\nDeviceTag:,Waist\nFirmwareVersion:,2.0.0\nOutputRate:,100Hz\n\nPacketCounter,SampleTimeFine,Acc_X,Acc_Y,Acc_Z,Gyr_X,Gyr_Y,Gyr_Z\n",
            [](int k, const Sample& s, std::string& l) {
              l += std::to_string(k + 1) + "," + std::to_string(10000LL * k);
              for (double v : s.a) l += "," + num(v);
              for (double v : s.g) l += "," + num(v * 180.0 / M_PI);
              l += "\n";
            });
  return p;
}

fs::path apdm() {
  const fs::path p = kDir / "apdm" / "apdm.csv";
  writeFile(p, "Test Name:,bench\nSample Rate:,100,Hz\nTime,Lumbar/Acceleration/X,Lumbar/Acceleration/Y,Lumbar/Acceleration/Z,Lumbar/Angular Velocity/X,Lumbar/Angular Velocity/Y,Lumbar/Angular Velocity/Z\ns,m/s^2,m/s^2,m/s^2,rad/s,rad/s,rad/s\n",
            [](int, const Sample& s, std::string& l) {
              l += num(s.t);
              for (double v : s.a) l += "," + num(v);
              for (double v : s.g) l += "," + num(v);
              l += "\n";
            });
  return p;
}

fs::path shimmer() {
  const fs::path p = kDir / "shimmer" / "shimmer.csv";
  writeFile(p, "\"sep=,\"\r\nS_1_Timestamp_Unix_CAL,S_1_Accel_WR_X_CAL,S_1_Accel_WR_Y_CAL,S_1_Accel_WR_Z_CAL,S_1_Gyro_X_CAL,S_1_Gyro_Y_CAL,S_1_Gyro_Z_CAL,\r\nms,m/(s^2),m/(s^2),m/(s^2),deg/s,deg/s,deg/s,\r\n",
            [](int, const Sample& s, std::string& l) {
              l += num(1.6e12 + s.t * 1000.0);
              for (double v : s.a) l += "," + num(v);
              for (double v : s.g) l += "," + num(v * 180.0 / M_PI);
              l += ",\r\n";
            });
  return p;
}

fs::path sensorLogger() {
  const fs::path d = kDir / "sensorlogger";
  const auto stream = [](int which) {
    return [which](int k, const Sample& s, std::string& l) {
      const double* v = which == 0 ? s.a : s.g;
      l += std::to_string(1700000000000000000LL + 10000000LL * k + which * 3000000LL) + "," + num(s.t) + "," + num(v[2]) + "," + num(v[1]) + "," + num(v[0]) + "\n";
    };
  };
  writeFile(d / "TotalAcceleration.csv", "time,seconds_elapsed,z,y,x\n", stream(0));
  writeFile(d / "Gyroscope.csv", "time,seconds_elapsed,z,y,x\n", stream(1));
  return d;
}

fs::path phyphox() {
  const fs::path d = kDir / "phyphox";
  writeFile(d / "Accelerometer.csv", "\"Time (s)\",\"X (m/s^2)\",\"Y (m/s^2)\",\"Z (m/s^2)\"\n", [](int, const Sample& s, std::string& l) {
    l += num(s.t) + "," + num(s.a[0]) + "," + num(s.a[1]) + "," + num(s.a[2]) + "\n";
  });
  writeFile(d / "Gyroscope.csv", "\"Time (s)\",\"X (rad/s)\",\"Y (rad/s)\",\"Z (rad/s)\"\n", [](int, const Sample& s, std::string& l) {
    l += num(s.t + 0.004) + "," + num(s.g[0]) + "," + num(s.g[1]) + "," + num(s.g[2]) + "\n";
  });
  return d;
}

fs::path generic() {
  const fs::path p = kDir / "generic" / "log.csv";
  writeFile(p, "time_ms;ax;ay;az;gx;gy;gz\n", [](int, const Sample& s, std::string& l) {
    l += num(s.t * 1000.0);
    for (double v : s.a) l += ";" + num(v / 9.80665);
    for (double v : s.g) l += ";" + num(v * 180.0 / M_PI);
    l += "\n";
  });
  return p;
}

void importOnce(benchmark::State& state, const fs::path& input, const io::ImportOptions& options) {
  for (auto _ : state) {
    const io::Recording r = io::readAnyRecording(input, options);
    benchmark::DoNotOptimize(r.samples.data());
    state.counters["samples"] = static_cast<double>(r.samples.size());
  }
}

void BM_ImportXsens(benchmark::State& s) { static const fs::path p = xsens(); importOnce(s, p, {}); }
void BM_ImportMovellaDot(benchmark::State& s) { static const fs::path p = dot(); importOnce(s, p, {}); }
void BM_ImportApdmCsv(benchmark::State& s) { static const fs::path p = apdm(); importOnce(s, p, {}); }
void BM_ImportShimmer(benchmark::State& s) { static const fs::path p = shimmer(); importOnce(s, p, {}); }
void BM_ImportSensorLogger(benchmark::State& s) { static const fs::path p = sensorLogger(); importOnce(s, p, {}); }
void BM_ImportPhyphox(benchmark::State& s) { static const fs::path p = phyphox(); importOnce(s, p, {}); }
void BM_ImportGenericCsv(benchmark::State& s) {
  static const fs::path p = generic();
  io::ImportOptions o;
  o.columns = io::parseColumnMap("t=time_ms,ax=ax,ay=ay,az=az,gx=gx,gy=gy,gz=gz");
  o.accelUnit = io::AccelUnit::G;
  o.gyroUnit = io::GyroUnit::DegPerSecond;
  o.timeUnit = io::TimeUnit::Milliseconds;
  importOnce(s, p, o);
}

}  // namespace

BENCHMARK(BM_ImportXsens)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_ImportMovellaDot)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_ImportApdmCsv)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_ImportShimmer)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_ImportSensorLogger)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_ImportPhyphox)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_ImportGenericCsv)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK_MAIN();
