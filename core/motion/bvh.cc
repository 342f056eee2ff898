#include "core/motion/bvh.h"

#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"

namespace aura {
namespace {

// Debian's Abseil has its own string_view; std::string_view does not convert implicitly.
inline absl::string_view Av(std::string_view s) { return {s.data(), s.size()}; }

constexpr std::string_view kChannelNames[] = {"Xposition", "Yposition", "Zposition",
                                              "Xrotation", "Yrotation", "Zrotation"};

struct Token {
  std::string_view text;
  int line;  // 1-based
};

// Lines without their terminators; "\r\n", "\n" and a lone "\r" all end a line.
std::vector<std::string_view> SplitLines(std::string_view text) {
  std::vector<std::string_view> lines;
  size_t start = 0;
  for (size_t i = 0; i < text.size(); ++i) {
    if (text[i] != '\n' && text[i] != '\r') continue;
    lines.push_back(text.substr(start, i - start));
    if (text[i] == '\r' && i + 1 < text.size() && text[i + 1] == '\n') ++i;
    start = i + 1;
  }
  if (start < text.size()) lines.push_back(text.substr(start));
  return lines;
}

void AppendTokens(std::string_view line, int line_number, std::vector<Token>* out) {
  size_t i = 0;
  auto blank = [](char c) { return c == ' ' || c == '\t' || c == '\v' || c == '\f'; };
  while (i < line.size()) {
    while (i < line.size() && blank(line[i])) ++i;
    size_t j = i;
    while (j < line.size() && !blank(line[j])) ++j;
    if (j > i) out->push_back({line.substr(i, j - i), line_number});
    i = j;
  }
}

bool ParseNumber(std::string_view s, double* value) {
  if (!s.empty() && s[0] == '+') s.remove_prefix(1);
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), *value);
  return ec == std::errc() && end == s.data() + s.size() && std::isfinite(*value);
}

class HierarchyParser {
 public:
  HierarchyParser(std::string_view label, std::vector<Token> tokens, int end_line)
      : label_(label), tokens_(std::move(tokens)), end_line_(end_line) {}

  absl::Status Parse(BvhClip* clip) {
    clip_ = clip;
    if (!Next("HIERARCHY")) return Error(Line(), "expected HIERARCHY");
    if (!Next("ROOT")) return Error(Line(), "expected ROOT");
    if (absl::Status s = ParseJoint(-1); !s.ok()) return s;
    if (i_ < tokens_.size()) {
      const Token& t = tokens_[i_];
      if (t.text == "}") return Error(t.line, "unbalanced braces: '}' without a matching '{'");
      if (t.text == "ROOT") return Error(t.line, "a second ROOT is not supported");
      return Error(t.line, absl::StrCat("unexpected '", Av(t.text), "' after the root joint"));
    }
    return absl::OkStatus();
  }

 private:
  int Line() const { return i_ < tokens_.size() ? tokens_[i_].line : end_line_; }
  bool Next(std::string_view word) {
    if (i_ >= tokens_.size() || tokens_[i_].text != word) return false;
    ++i_;
    return true;
  }
  absl::Status Error(int line, std::string_view what) const {
    return absl::InvalidArgumentError(absl::StrCat(Av(label_), ":", line, ": ", Av(what)));
  }
  absl::Status Vector(Eigen::Vector3d* v) {
    for (int k = 0; k < 3; ++k) {
      if (i_ >= tokens_.size()) return Error(end_line_, "OFFSET needs 3 numbers");
      if (!ParseNumber(tokens_[i_].text, &(*v)[k])) {
        return Error(tokens_[i_].line, absl::StrCat("bad number '", Av(tokens_[i_].text), "'"));
      }
      ++i_;
    }
    return absl::OkStatus();
  }

  // After ROOT/JOINT: the name (rest of that line, spaces kept), then the braced body.
  absl::Status ParseJoint(int parent) {
    const int keyword_line = tokens_[i_ - 1].line;
    std::vector<std::string_view> words;
    while (i_ < tokens_.size() && tokens_[i_].line == keyword_line && tokens_[i_].text != "{") {
      words.push_back(tokens_[i_++].text);
    }
    if (words.empty()) return Error(keyword_line, "joint without a name");
    const int index = static_cast<int>(clip_->joints.size());
    clip_->joints.push_back({});
    clip_->joints[index].name =
        absl::StrJoin(words, " ", [](std::string* out, std::string_view w) { out->append(w); });
    clip_->joints[index].parent = parent;
    clip_->joints[index].first_channel = channel_count_;
    if (!Next("{")) return Error(Line(), "expected '{' after joint name");
    for (;;) {
      if (i_ >= tokens_.size()) {
        return Error(end_line_,
                     absl::StrCat("unbalanced braces: joint '", clip_->joints[index].name,
                                  "' opened at line ", keyword_line, " is not closed"));
      }
      const Token t = tokens_[i_++];
      if (t.text == "}") return absl::OkStatus();
      if (t.text == "OFFSET") {
        if (absl::Status s = Vector(&clip_->joints[index].offset); !s.ok()) return s;
      } else if (t.text == "CHANNELS") {
        double n = 0;
        if (i_ >= tokens_.size() || !ParseNumber(tokens_[i_].text, &n) || n < 0 || n > 6 ||
            n != std::floor(n)) {
          return Error(t.line, "CHANNELS needs a count from 0 to 6");
        }
        ++i_;
        for (int k = 0; k < static_cast<int>(n); ++k) {
          if (i_ >= tokens_.size()) return Error(t.line, "too few channel names");
          const Token& c = tokens_[i_++];
          int found = -1;
          for (int m = 0; m < 6; ++m) {
            if (c.text == kChannelNames[m]) found = m;
          }
          if (found < 0) return Error(c.line, absl::StrCat("unknown channel '", Av(c.text), "'"));
          clip_->joints[index].channels.push_back(static_cast<BvhChannel>(found));
        }
        clip_->joints[index].first_channel = channel_count_;
        channel_count_ += static_cast<int>(n);
      } else if (t.text == "JOINT") {
        if (absl::Status s = ParseJoint(index); !s.ok()) return s;
      } else if (t.text == "End") {
        if (!Next("Site") || !Next("{") || !Next("OFFSET")) {
          return Error(t.line, "expected 'End Site { OFFSET x y z }'");
        }
        if (absl::Status s = Vector(&clip_->joints[index].end_site); !s.ok()) return s;
        if (!Next("}")) return Error(Line(), "expected '}' closing End Site");
        clip_->joints[index].has_end_site = true;
      } else {
        return Error(t.line, absl::StrCat("unexpected '", Av(t.text), "' in joint '",
                                          clip_->joints[index].name, "'"));
      }
    }
  }

  std::string_view label_;
  std::vector<Token> tokens_;
  int end_line_;
  size_t i_ = 0;
  int channel_count_ = 0;
  BvhClip* clip_ = nullptr;
};

}  // namespace

std::string_view BvhChannelName(BvhChannel channel) {
  return kChannelNames[static_cast<int>(channel)];
}

int BvhClip::NumChannels() const {
  int n = 0;
  for (const BvhJoint& j : joints) n += static_cast<int>(j.channels.size());
  return n;
}

int BvhClip::JointIndex(std::string_view name) const {
  for (size_t j = 0; j < joints.size(); ++j) {
    if (joints[j].name == name) return static_cast<int>(j);
  }
  return -1;
}

std::vector<std::vector<int>> BvhClip::Children() const {
  std::vector<std::vector<int>> children(joints.size());
  for (size_t j = 1; j < joints.size(); ++j) {
    if (joints[j].parent >= 0) children[joints[j].parent].push_back(static_cast<int>(j));
  }
  return children;
}

absl::StatusOr<BvhClip> ParseBvh(std::string_view text, std::string_view label) {
  const std::vector<std::string_view> lines = SplitLines(text);
  std::vector<Token> tokens;
  size_t motion = 0;
  for (; motion < lines.size(); ++motion) {
    std::vector<Token> line_tokens;
    AppendTokens(lines[motion], static_cast<int>(motion) + 1, &line_tokens);
    if (!line_tokens.empty() && line_tokens[0].text == "MOTION") break;
    tokens.insert(tokens.end(), line_tokens.begin(), line_tokens.end());
  }
  const int motion_line = static_cast<int>(motion) + 1;
  BvhClip clip;
  HierarchyParser parser(label, std::move(tokens), motion_line);
  if (absl::Status s = parser.Parse(&clip); !s.ok()) return s;
  auto error = [&](int line, std::string_view what) {
    return absl::InvalidArgumentError(absl::StrCat(Av(label), ":", line, ": ", Av(what)));
  };
  if (motion >= lines.size()) return error(motion_line, "missing MOTION section");

  // "Frames: N" and "Frame Time: t" on the next non-blank lines.
  size_t l = motion + 1;
  auto next_tokens = [&](std::vector<Token>* out) {
    out->clear();
    while (l < lines.size() && out->empty()) {
      AppendTokens(lines[l], static_cast<int>(l) + 1, out);
      ++l;
    }
  };
  std::vector<Token> t;
  double header_frames = 0;
  next_tokens(&t);
  if (t.size() != 2 || t[0].text != "Frames:" || !ParseNumber(t[1].text, &header_frames) ||
      header_frames < 0) {
    return error(static_cast<int>(l), "expected 'Frames: <count>'");
  }
  next_tokens(&t);
  if (t.size() != 3 || t[0].text != "Frame" || t[1].text != "Time:" ||
      !ParseNumber(t[2].text, &clip.frame_time_s) || clip.frame_time_s <= 0) {
    return error(static_cast<int>(l), "expected 'Frame Time: <seconds>' (positive)");
  }

  const int channels = clip.NumChannels();
  std::vector<double> values;
  values.reserve(static_cast<size_t>(header_frames + 1) * channels);
  int data_frames = 0;
  for (;;) {
    next_tokens(&t);  // blank lines between frames and at the end are skipped
    if (t.empty()) break;
    const int line = t[0].line;
    if (static_cast<int>(t.size()) != channels) {
      return error(line, absl::StrCat("frame ", data_frames, " has ", t.size(),
                                      " values, expected ", channels));
    }
    for (const Token& v : t) {
      double x;
      if (!ParseNumber(v.text, &x))
        return error(line, absl::StrCat("bad number '", Av(v.text), "'"));
      values.push_back(x);
    }
    ++data_frames;
  }
  const int declared = static_cast<int>(header_frames);
  if (declared != data_frames) {
    const std::string what =
        absl::StrCat("header says ", declared, " frames but ", data_frames, " data lines follow");
    if (std::abs(declared - data_frames) > 1) return error(motion_line + 1, what);
    clip.warnings.push_back(absl::StrCat(Av(label), ": ", what, "; using ", data_frames));
  }
  clip.frames = Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(
      values.data(), data_frames, channels);
  return clip;
}

absl::StatusOr<BvhClip> ReadBvhFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return absl::NotFoundError(absl::StrCat(path, ": cannot open"));
  std::stringstream buffer;
  buffer << in.rdbuf();
  return ParseBvh(buffer.str(), path);
}

}  // namespace aura
