// DIR/episode.html: the player (assets/viewer/episode.html, built in) with the episode's
// document, the frames' times and the activation timeline written into it.
#include "edi/engine/atomic_file.hpp"
#include "edi/render/recorder.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

namespace edi::render {
namespace detail {
extern const char* const kViewerTemplate;
}

namespace {
double rounded(double v, double unit) { return std::round(v / unit) * unit; }
}  // namespace

void Recorder::write_episode(const std::string& episode_json) const {
  engine::write_file_atomic((std::filesystem::path(def_.dir) / "episode.json").string(), episode_json);
  write_viewer(episode_json);
}

void Recorder::write_viewer(const std::string& episode_json) const {
  nlohmann::json d;
  d["episode"] = nlohmann::json::parse(episode_json);
  nlohmann::json times = nlohmann::json::array();
  for (double t : frame_times_) times.push_back(rounded(t, 0.001));
  d["frames"] = {{"dir", "frames"},
                 {"fps", def_.fps},
                 {"width", def_.width},
                 {"height", def_.height},
                 {"camera", camera_ == Camera::follow ? "follow" : "floor"},
                 {"times", std::move(times)}};
  // The activation at most 2,000 times across: each column the strongest of its samples,
  // so that a short burst still shows.
  const std::size_t per = std::max<std::size_t>(1, (samples_.size() + 1999) / 2000);
  nlohmann::json ts = nlohmann::json::array(), degree = nlohmann::json::array();
  for (std::size_t b = 0; b < behaviors_.size(); ++b) {
    nlohmann::json row = nlohmann::json::array();
    for (std::size_t i = 0; i < samples_.size(); i += per) {
      double m = 0;
      for (std::size_t j = i; j < std::min(samples_.size(), i + per); ++j)
        if (b < samples_[j].activation.size()) m = std::max(m, samples_[j].activation[b]);
      row.push_back(rounded(m, 0.01));
    }
    degree.push_back(std::move(row));
  }
  for (std::size_t i = 0; i < samples_.size(); i += per) ts.push_back(rounded(samples_[i].t, 0.01));
  d["timeline"] = {{"t", std::move(ts)}, {"behaviors", behaviors_}, {"degree", std::move(degree)}};
  nlohmann::json colors = nlohmann::json::array();
  for (std::size_t i = 0; i < 20; ++i) {
    const Rgb8 c = behavior_color(i);
    char hex[8];
    std::snprintf(hex, sizeof hex, "#%02x%02x%02x", c[0], c[1], c[2]);
    colors.push_back(hex);
  }
  d["colors"] = std::move(colors);
  // Inside a <script> element: no '<' at all ("</script>" would end it), as JSON's \u003c.
  std::string data;
  for (char c : d.dump()) data += c == '<' ? std::string("\\u003c") : std::string(1, c);
  std::string page = detail::kViewerTemplate;
  const std::string marker = "/*EDI_VIEWER_DATA*/";
  page.replace(page.find(marker), marker.size(), data);
  engine::write_file_atomic((std::filesystem::path(def_.dir) / "episode.html").string(), page);
}

}  // namespace edi::render
