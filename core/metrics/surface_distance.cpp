#include "core/metrics/surface_distance.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/metrics/soup_preconditions.hpp"
#include "core/metrics/triangle_bvh.hpp"

namespace mesh567::metrics {
namespace {

// Fixed-size chunks handed out on demand keep the threads busy whatever the local query cost; which
// thread measures a sample never affects its distance, and all reductions happen afterwards in order.
constexpr std::size_t kChunk = 4096;

// Neumaier's compensated sum: millions of similar terms summed naively lose digits in proportion to
// their count, which would show as a mean of a constant distance that is not that constant.
class CompensatedSum {
 public:
  void add(double x) {
    const double t = sum_ + x;
    compensation_ += std::fabs(sum_) >= std::fabs(x) ? (sum_ - t) + x : (x - t) + sum_;
    sum_ = t;
  }
  double value() const { return sum_ + compensation_; }

 private:
  double sum_ = 0.0;
  double compensation_ = 0.0;
};

struct OneSided {
  double max = 0.0;
  Vec3 at;
  double integral = 0.0;          // of d over the surface
  double squared_integral = 0.0;  // of d^2 over the surface
  double area = 0.0;
  std::uint64_t samples = 0;
};

std::vector<double> distances(const SurfaceSamples& samples, const TriangleBvh& target, unsigned threads) {
  std::vector<double> result(samples.points.size());
  const std::size_t chunks = (samples.points.size() + kChunk - 1) / kChunk;
  std::atomic<std::size_t> next{0};
  const auto work = [&] {
    for (std::size_t chunk = next++; chunk < chunks; chunk = next++) {
      const std::size_t end = std::min(samples.points.size(), (chunk + 1) * kChunk);
      for (std::size_t i = chunk * kChunk; i < end; ++i) result[i] = target.nearest(samples.points[i]).distance;
    }
  };
  const std::size_t workers = std::min<std::size_t>(threads, chunks);
  std::vector<std::thread> pool;
  pool.reserve(workers > 0 ? workers - 1 : 0);
  for (std::size_t w = 1; w < workers; ++w) pool.emplace_back(work);
  work();
  for (std::thread& t : pool) t.join();
  return result;
}

OneSided measure(const TriangleSoup& from, const TriangleBvh& to, const SurfaceDistanceOptions& options,
                 unsigned threads) {
  const SurfaceSamples samples = sample_surface(from, options.sampling);
  const std::vector<double> d = distances(samples, to, threads);
  OneSided result;
  result.at = samples.points.front();
  CompensatedSum integral;
  CompensatedSum squared_integral;
  // The weights' own sum, not the summed face areas, so that a constant distance averages to itself.
  CompensatedSum area;
  for (std::size_t i = 0; i < d.size(); ++i) {
    if (d[i] > result.max) {
      result.max = d[i];
      result.at = samples.points[i];
    }
    integral.add(samples.weights[i] * d[i]);
    squared_integral.add(samples.weights[i] * (d[i] * d[i]));
    area.add(samples.weights[i]);
  }
  result.integral = integral.value();
  result.squared_integral = squared_integral.value();
  result.area = area.value();
  result.samples = d.size();
  return result;
}

double ratio(double numerator, double denominator) { return denominator > 0.0 ? numerator / denominator : 0.0; }

double diagonal(const TriangleSoup& soup) {
  Vec3 lo = soup.positions[soup.triangles.front()[0]];
  Vec3 hi = lo;
  for (const Triangle& t : soup.triangles) {
    for (const VertexIndex v : t) {
      const Vec3& p = soup.positions[v];
      lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
      hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
    }
  }
  return norm(hi - lo);
}

nlohmann::json number(double value) {
  if (std::isfinite(value)) return value;
  return nullptr;
}

nlohmann::json point(const Vec3& p) { return nlohmann::json::array({p.x, p.y, p.z}); }

}  // namespace

SurfaceDistance surface_distance(const TriangleSoup& a, const TriangleSoup& b, const SurfaceDistanceOptions& options) {
  require_measurable(a, "surface_distance (mesh A)");
  require_measurable(b, "surface_distance (mesh B)");
  const unsigned threads = options.threads > 0 ? options.threads : std::max(1u, std::thread::hardware_concurrency());

  OneSided forward;
  {
    const TriangleBvh to_b(b);
    forward = measure(a, to_b, options, threads);
  }
  const OneSided backward = measure(b, TriangleBvh(a), options, threads);

  SurfaceDistance result;
  result.forward = forward.max;
  result.backward = backward.max;
  result.symmetric = std::max(forward.max, backward.max);
  result.diagonal = diagonal(a);
  if (result.diagonal > 0.0) {
    result.relative = result.symmetric / result.diagonal;
  } else {
    result.relative = result.symmetric > 0.0 ? std::numeric_limits<double>::infinity() : 0.0;
  }
  const double area = forward.area + backward.area;
  result.mean = ratio(forward.integral + backward.integral, area);
  result.rms = std::sqrt(ratio(forward.squared_integral + backward.squared_integral, area));
  result.forward_mean = ratio(forward.integral, forward.area);
  result.forward_rms = std::sqrt(ratio(forward.squared_integral, forward.area));
  result.backward_mean = ratio(backward.integral, backward.area);
  result.backward_rms = std::sqrt(ratio(backward.squared_integral, backward.area));
  result.forward_at = forward.at;
  result.backward_at = backward.at;
  result.forward_samples = forward.samples;
  result.backward_samples = backward.samples;
  return result;
}

nlohmann::json to_json(const SurfaceDistance& distance) {
  return {
      {"forward", number(distance.forward)},
      {"backward", number(distance.backward)},
      {"symmetric", number(distance.symmetric)},
      {"relative", number(distance.relative)},
      {"rms", number(distance.rms)},
      {"mean", number(distance.mean)},
      {"diagonal", number(distance.diagonal)},
      {"forward_mean", number(distance.forward_mean)},
      {"forward_rms", number(distance.forward_rms)},
      {"backward_mean", number(distance.backward_mean)},
      {"backward_rms", number(distance.backward_rms)},
      {"forward_samples", distance.forward_samples},
      {"backward_samples", distance.backward_samples},
      {"forward_at", point(distance.forward_at)},
      {"backward_at", point(distance.backward_at)},
  };
}

}  // namespace mesh567::metrics
