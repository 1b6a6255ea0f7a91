// Frame-tree comparison and its HTML report (frame_compare.hpp).
#include "stringnet/render/frame_compare.hpp"

#include <algorithm>
#include <atomic>
#include <cctype>
#include <cstdio>
#include <exception>
#include <fstream>
#include <iterator>
#include <map>
#include <mutex>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "stringnet/render/png_io.hpp"

namespace stringnet::render {

namespace fs = std::filesystem;

namespace {

/// Every *.png under `root` by relative path ('/'-separated), sorted.
std::map<std::string, fs::path> list_pngs(const fs::path& root) {
  std::map<std::string, fs::path> out;
  for (const fs::directory_entry& e : fs::recursive_directory_iterator(root))
    if (e.is_regular_file() && e.path().extension() == ".png")
      out.emplace(e.path().lexically_relative(root).generic_string(), e.path());
  return out;
}

std::vector<std::uint8_t> read_bytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::invalid_argument(path.string() + ": cannot be read");
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

Image decode(const std::vector<std::uint8_t>& bytes, const fs::path& path) {
  try {
    return decode_png(bytes.data(), bytes.size());
  } catch (const std::runtime_error& e) {
    throw std::invalid_argument(path.string() + ": is not a readable PNG (" + e.what() + ")");
  }
}

/// The report's copy of a frame: <report>/<side>/<name>.
fs::path report_path(const fs::path& report, const char* side, const std::string& name) {
  fs::path p = report / side / name;
  fs::create_directories(p.parent_path());
  return p;
}

/// Compares one frame present on both sides; writes its report images when it differs.
FrameResult compare_one(const std::string& name, const fs::path& e_path, const fs::path& a_path,
                        const FrameCompareOptions& options) {
  FrameResult r;
  r.name = name;
  const std::vector<std::uint8_t> e_bytes = read_bytes(e_path), a_bytes = read_bytes(a_path);
  if (e_bytes == a_bytes) {
    r.identical_file = true;
    return r;
  }
  const Image expected = decode(e_bytes, e_path), actual = decode(a_bytes, a_path);
  if (expected.width != actual.width || expected.height != actual.height)
    throw std::invalid_argument(name + ": sizes differ: " + std::to_string(expected.width) + "x" +
                                std::to_string(expected.height) + " (" + e_path.string() +
                                ") and " + std::to_string(actual.width) + "x" +
                                std::to_string(actual.height) + " (" + a_path.string() + ")");
  const ImageComparison c = compare_images(expected, actual, options.tolerance);
  r.differing = c.differing;
  r.differing_share = c.differing_share();
  r.max_delta = c.max_delta;
  r.verdict = c.within(options.tolerance) ? FrameVerdict::same : FrameVerdict::differs;
  if (!options.report_dir.empty() && r.verdict == FrameVerdict::differs) {
    // The diff image only for the frames that differ (a second pass over those few).
    const ImageComparison d = compare_images(expected, actual, options.tolerance, true);
    fs::copy_file(e_path, report_path(options.report_dir, "expected", name),
                  fs::copy_options::overwrite_existing);
    fs::copy_file(a_path, report_path(options.report_dir, "actual", name),
                  fs::copy_options::overwrite_existing);
    write_png(report_path(options.report_dir, "diff", name), d.diff);
  }
  return r;
}

std::string html_escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

/// A relative URL of a report file: every byte but [A-Za-z0-9/._-] percent-encoded.
std::string url(const std::string& side, const std::string& name) {
  std::string out = side + "/";
  for (unsigned char c : name) {
    if (std::isalnum(c) || c == '/' || c == '.' || c == '_' || c == '-') {
      out += static_cast<char>(c);
    } else {
      char buf[4];
      std::snprintf(buf, sizeof buf, "%%%02X", c);
      out += buf;
    }
  }
  return out;
}

void write_report(const FrameTreeComparison& cmp, const FrameCompareOptions& options) {
  std::ostringstream h;
  h << "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>stringnet compare</title>\n"
       "<style>body{font-family:sans-serif;margin:1em}table{border-collapse:collapse;width:100%}"
       "td,th{border:1px solid #ccc;padding:4px;vertical-align:top}td img{width:100%}"
       "th{background:#eee}.n{white-space:nowrap}</style></head><body>\n"
    << "<h1>stringnet compare</h1>\n<p>expected: <code>" << html_escape(cmp.expected_dir.string())
    << "</code><br>actual: <code>" << html_escape(cmp.actual_dir.string()) << "</code><br>"
    << cmp.frames.size() << " frames: " << cmp.count(FrameVerdict::same) << " same, "
    << cmp.count(FrameVerdict::differs) << " differ, " << cmp.count(FrameVerdict::missing)
    << " missing, " << cmp.count(FrameVerdict::extra) << " extra. A pixel differs when a channel "
    << "is off by more than " << options.tolerance.channel << "; a frame differs when more than "
    << 100.0 * options.tolerance.pixel_share << " % of its pixels do.</p>\n";
  if (cmp.same()) {
    h << "<p>All frames are the same.</p>\n";
  } else {
    h << "<table><tr><th>frame</th><th>expected</th><th>actual</th><th>diff (red: beyond "
         "tolerance)</th></tr>\n";
    for (const FrameResult& f : cmp.frames) {
      if (f.verdict == FrameVerdict::same) continue;
      const std::string name = html_escape(f.name);
      h << "<tr><td class=\"n\">" << name << "<br>" << verdict_name(f.verdict);
      if (f.verdict == FrameVerdict::differs)
        h << "<br>" << f.differing << " px (" << 100.0 * f.differing_share << " %)<br>max delta "
          << f.max_delta;
      h << "</td>";
      const auto cell = [&](const char* side, bool present) {
        h << "<td>";
        if (present) h << "<img src=\"" << url(side, f.name) << "\" alt=\"" << side << "\">";
        h << "</td>";
      };
      cell("expected", f.verdict != FrameVerdict::extra);
      cell("actual", f.verdict != FrameVerdict::missing);
      cell("diff", f.verdict == FrameVerdict::differs);
      h << "</tr>\n";
    }
    h << "</table>\n";
  }
  h << "</body></html>\n";
  const fs::path index = options.report_dir / "index.html";
  std::ofstream out(index);
  out << h.str();
  if (!out) throw std::runtime_error(index.string() + ": cannot be written");
}

}  // namespace

const char* verdict_name(FrameVerdict v) {
  switch (v) {
    case FrameVerdict::same: return "same";
    case FrameVerdict::differs: return "differs";
    case FrameVerdict::missing: return "missing";
    case FrameVerdict::extra: return "extra";
  }
  return "?";
}

int FrameTreeComparison::count(FrameVerdict v) const {
  return static_cast<int>(std::count_if(frames.begin(), frames.end(),
                                        [v](const FrameResult& f) { return f.verdict == v; }));
}

bool FrameTreeComparison::same() const {
  return std::all_of(frames.begin(), frames.end(),
                     [](const FrameResult& f) { return f.verdict == FrameVerdict::same; });
}

fs::path frames_root(const fs::path& path) {
  if (!fs::is_directory(path)) throw std::invalid_argument(path.string() + ": is not a folder");
  return fs::is_directory(path / "frames") ? path / "frames" : path;
}

FrameTreeComparison compare_frame_trees(const fs::path& expected, const fs::path& actual,
                                        const FrameCompareOptions& options) {
  FrameTreeComparison cmp;
  cmp.expected_dir = frames_root(expected);
  cmp.actual_dir = frames_root(actual);
  const auto e_files = list_pngs(cmp.expected_dir), a_files = list_pngs(cmp.actual_dir);
  if (e_files.empty())
    throw std::invalid_argument(cmp.expected_dir.string() + ": has no PNG frames");
  if (a_files.empty()) throw std::invalid_argument(cmp.actual_dir.string() + ": has no PNG frames");
  if (!options.report_dir.empty()) {
    for (const char* side : {"expected", "actual", "diff"})
      fs::remove_all(options.report_dir / side);
    fs::create_directories(options.report_dir);
  }

  std::vector<std::string> both;
  for (const auto& [name, path] : e_files) {
    if (a_files.count(name))
      both.push_back(name);
    else
      cmp.frames.push_back({name, FrameVerdict::missing});
  }
  for (const auto& [name, path] : a_files)
    if (!e_files.count(name)) cmp.frames.push_back({name, FrameVerdict::extra});

  std::vector<FrameResult> results(both.size());
  std::vector<std::string> errors;
  std::exception_ptr failure;  // an internal error (the report cannot be written, ...)
  std::mutex errors_mutex;
  std::atomic<std::size_t> next{0};
  const auto work = [&] {
    for (std::size_t i; (i = next++) < both.size();) {
      try {
        results[i] = compare_one(both[i], e_files.at(both[i]), a_files.at(both[i]), options);
      } catch (const std::invalid_argument& e) {
        const std::lock_guard<std::mutex> lock(errors_mutex);
        errors.push_back(e.what());
      } catch (...) {
        const std::lock_guard<std::mutex> lock(errors_mutex);
        if (!failure) failure = std::current_exception();
      }
    }
  };
  const unsigned hw = std::max(1u, std::thread::hardware_concurrency());
  const std::size_t threads =
      std::min<std::size_t>(options.threads > 0 ? unsigned(options.threads) : hw, both.size());
  std::vector<std::thread> pool;
  for (std::size_t t = 1; t < threads; ++t) pool.emplace_back(work);
  work();
  for (std::thread& t : pool) t.join();
  if (failure) std::rethrow_exception(failure);
  if (!errors.empty()) {
    std::sort(errors.begin(), errors.end());
    std::string msg = std::to_string(errors.size()) + " frame(s) cannot be compared:";
    for (const std::string& e : errors) msg += "\n  " + e;
    throw std::invalid_argument(msg);
  }

  cmp.frames.insert(cmp.frames.end(), results.begin(), results.end());
  std::sort(cmp.frames.begin(), cmp.frames.end(),
            [](const FrameResult& a, const FrameResult& b) { return a.name < b.name; });
  if (!options.report_dir.empty()) write_report(cmp, options);
  return cmp;
}

}  // namespace stringnet::render
