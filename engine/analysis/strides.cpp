#include "analysis/strides.hpp"

#include <algorithm>

#include "control/biped2d_inputs.hpp"
#include "core/parallel.hpp"
#include "terrain/terrain2d.hpp"

namespace walklab::analysis {

namespace in = control::biped2d_inputs;

double Stride::at(int variable, double p) const {
  if (phase.empty()) return 0.0;
  if (p <= phase.front()) return values.front()[variable];
  if (p >= phase.back()) return values.back()[variable];
  const auto upper = std::upper_bound(phase.begin(), phase.end(), p);
  const std::size_t j = static_cast<std::size_t>(upper - phase.begin());
  const double span = phase[j] - phase[j - 1];
  const double f = span > 0.0 ? (p - phase[j - 1]) / span : 0.0;
  return values[j - 1][variable] + f * (values[j][variable] - values[j - 1][variable]);
}

void StrideRecorder::sample(double time, const KinematicValues& values) {
  times_.push_back(time);
  current_.values.push_back(values);
}

void StrideRecorder::observe(const trial::Trial2D& trial) {
  const biped2d::State& s = trial.state();
  observe(s.time, {s.foot_touching(biped2d::kRight), s.foot_touching(biped2d::kLeft)},
          [&](int stance_leg) {
            const auto raw = in::read_inputs(s, stance_leg);
            KinematicValues v{};
            for (int i = 0; i < kKinematicVariables; ++i) v[i] = raw[i];  // the angle inputs come first
            return v;
          });
}

void StrideRecorder::observe(double time, const std::array<bool, 2>& touching,
                             const std::function<KinematicValues(int stance_leg)>& read) {
  if (!primed_) {
    was_touching_ = touching;
    primed_ = true;
    return;
  }
  // A heel strike: a foot that was in the air is down. Only the other foot's ends a stride.
  int strike = -1;
  for (int leg = 0; leg < 2; ++leg)
    if (touching[leg] && !was_touching_[leg] && (!open_ || leg != current_.stance_leg))
      strike = leg;
  was_touching_ = touching;

  if (strike >= 0) {
    if (open_) {
      sample(time, read(current_.stance_leg));  // the stride's last sample, in its own stance reference
      current_.duration = time - current_.start_time;
      if (current_.duration > 0.0) {
        current_.phase.resize(times_.size());
        for (std::size_t i = 0; i < times_.size(); ++i)
          current_.phase[i] = (times_[i] - current_.start_time) / current_.duration;
        current_.phase.back() = 1.0;
        strides_.push_back(std::move(current_));
      }
    }
    current_ = Stride{};
    times_.clear();
    current_.start_time = time;
    current_.stance_leg = strike;
    open_ = true;
    sample(time, read(strike));
    next_sample_ = time + interval_;
    return;
  }
  if (open_ && time >= next_sample_) {
    sample(time, read(current_.stance_leg));
    next_sample_ += interval_;
  }
}

StrideCollection collect_strides(const biped2d::Params& params,
                                 const control::Controller& controller,
                                 const trial::TrialConfig& config,
                                 const StrideCollectionOptions& o) {
  terrain::RoughTerrainSpec spec;
  spec.roughness = o.roughness;
  return collect_strides_with(o, [&](std::uint64_t seed) {
    const terrain::Terrain2D terrain = terrain::make_rough_terrain(seed, spec);
    trial::Trial2D trial(params, terrain, controller, config);
    StrideRecorder recorder(o.sample_interval);
    recorder.observe(trial);
    while (!trial.finished()) {
      trial.step();
      recorder.observe(trial);
    }
    return TrialStrides{recorder.take_strides(), trial.result().fell()};
  });
}

StrideCollection collect_strides_with(const StrideCollectionOptions& o,
                                      const std::function<TrialStrides(std::uint64_t)>& run_trial) {
  // Fixed batch size: which trials run never depends on the thread count.
  constexpr int kBatch = 16;
  StrideCollection out;
  std::vector<std::vector<Stride>> batch(kBatch);
  std::vector<char> fell(kBatch);
  while (static_cast<int>(out.strides.size()) < o.min_strides && out.trials < o.max_trials) {
    const int count = std::min(kBatch, o.max_trials - out.trials);
    const int first = out.trials;
    parallel_for(count, o.threads, [&](int i) {
      TrialStrides t = run_trial(o.first_seed + static_cast<std::uint64_t>(first + i));
      fell[i] = t.fell;
      batch[i] = std::move(t.strides);
    });
    for (int i = 0; i < count; ++i) {
      ++out.trials;
      out.fell += fell[i];
      if (fell[i] && !o.include_falls) continue;
      bool used = false;
      for (std::size_t k = static_cast<std::size_t>(std::max(0, o.skip_first)); k < batch[i].size();
           ++k) {
        Stride& stride = batch[i][k];
        if (stride.duration < o.min_duration || stride.duration > o.max_duration) continue;
        out.strides.push_back(std::move(stride));
        used = true;
      }
      out.used_trials += used;
    }
    if (o.progress) o.progress(static_cast<int>(out.strides.size()), out.trials);
  }
  return out;
}

}  // namespace walklab::analysis
