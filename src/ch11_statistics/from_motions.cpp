// ch11_statistics/from_motions.cpp — ch.7 transfer functions as plain ch.11 data, and the green
// water / slamming table [R815 ch.11.5-11.6].
#include <cmath>

#include "ch11_statistics/ch11_statistics.hpp"

#include <optional>
#include "core/dof.hpp"

namespace seastrip::ch11 {

std::vector<TransferFunction> motion_transfer_functions(const ch07::Rao& rao) {
  std::vector<TransferFunction> out;
  for (Dof d : all_dofs)
    for (std::size_t s = 0; s < rao.n_speeds(); ++s) {
      TransferFunction tf = empty_transfer_function(rao, s, std::string(name(d)), is_rotation(d) ? "rad/m" : "m/m");
      tf.key = ResponseKey::of_motion(d, 0);
      for (std::size_t h = 0; h < rao.n_headings(); ++h)
        for (std::size_t w = 0; w < rao.n_frequencies(); ++w)
          tf.amplitude[h * rao.n_frequencies() + w] = std::abs(rao.at(s, h, w)(idx(d)));
      out.push_back(std::move(tf));
    }
  return out;
}

std::vector<TransferFunction> relative_motion_transfer_functions(const ch07::Rao& rao,
                                                                 const ch07::PointMotions& points) {
  std::vector<TransferFunction> out;
  for (std::size_t p = 0; p < points.points.size(); ++p)
    for (std::size_t s = 0; s < rao.n_speeds(); ++s) {
      TransferFunction tf = empty_transfer_function(rao, s, points.points[p].name, "m/m");
      tf.key = ResponseKey::of_point(ResponseKey::Kind::relative_motion, p);
      for (std::size_t h = 0; h < rao.n_headings(); ++h)
        for (std::size_t w = 0; w < rao.n_frequencies(); ++w)
          tf.amplitude[h * rao.n_frequencies() + w] = std::abs(points.response[p][rao.flat(s, h, w)].relative_motion);
      out.push_back(std::move(tf));
    }
  return out;
}

EventEntry event_entry(const TransferFunction& relative, std::size_t heading, const EventSite& site,
                       std::size_t sea_index, const ch10::WaveSpectrum& sea, const Water& water,
                       const EventOptions& options) {
  return event_entry(relative, spectral_grid(relative, heading, sea, water), site, sea_index, options, water.g);
}

EventEntry event_entry(const TransferFunction& relative, const SpectralGrid& grid, const EventSite& site,
                       std::size_t sea_index, const EventOptions& options, double g,
                       const TransferFunction* relative_velocity) {
  std::optional<ResponseStatistics> velocity;
  if (relative_velocity != nullptr) velocity = response_statistics(*relative_velocity, grid);
  return event_entry(response_statistics(relative, grid), relative, relative.headings_rad[grid.heading], site,
                     sea_index, options, g, velocity ? &*velocity : nullptr);
}

EventEntry event_entry(const ResponseStatistics& st, const TransferFunction& relative, double heading_rad,
                       const EventSite& site, std::size_t sea_index, const EventOptions& options, double g,
                       const ResponseStatistics* relative_velocity) {
  EventEntry e;
  e.sea_state = sea_index;
  e.speed_ms = relative.speed_ms;
  e.heading_rad = heading_rad;
  e.point = site.name;
  e.significant_amplitude = st.significant_amplitude;
  if (site.green_water) {
    e.event = "green_water";
    const double swell = site.swell_applies ? static_swell_up(options.swell, options.breadth,
                                                              options.entrance_length, relative.speed_ms, g)
                                            : 0.0;
    const double c_dyn = site.swell_applies ? options.swell.dynamic_factor : 1.0;
    e.level = site.level - swell;  // effective freeboard
    e.stats = green_water(st.moments, site.level, swell, c_dyn);
  } else {
    e.event = "slamming";
    e.level = site.level;
    // The re-entry velocity: m0 of the relative velocity's own transfer function when given (with
    // the -V theta term of SLAM_VELOCITY SUBSTANTIAL), else m2 of the relative motion.
    e.stats = relative_velocity != nullptr
                  ? slamming(st.moments, relative_velocity->moments.m0, site.level, options.critical_velocity)
                  : slamming(st.moments, site.level, options.critical_velocity);
  }
  return e;
}

std::vector<EventEntry> events(const std::vector<TransferFunction>& relative, const std::vector<EventSite>& sites,
                               const std::vector<ch10::WaveSpectrum>& seas, const Water& water,
                               const EventOptions& options) {
  std::vector<EventEntry> out;
  for (std::size_t s = 0; s < seas.size(); ++s)
    for (const auto& site : sites)
      for (const auto& tf : relative) {
        if (tf.response != site.name) continue;
        for (std::size_t h = 0; h < tf.n_headings(); ++h)
          out.push_back(event_entry(tf, h, site, s, seas[s], water, options));
      }
  return out;
}

}  // namespace seastrip::ch11
