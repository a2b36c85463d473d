#include "replan/harness/run_page.h"

#include <fmt/format.h>

#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>
#include <vector>

#include "replan/common/error.h"

namespace replan {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

std::string Escape(const std::string& text) { return HtmlEscape(text); }

std::string Str(const json& e, const char* key) {
  if (!e.contains(key)) return "";
  return e[key].is_string() ? e[key].get<std::string>() : e[key].dump();
}

std::string Verdict(const json& e) {
  const bool ok = e.value("accept", false);
  const bool inconclusive = e.value("inconclusive", false);
  return fmt::format("<p class=\"{}\">verifier: {} — {}</p>\n", ok ? "ok" : "bad",
                     inconclusive ? "inconclusive" : ok ? "accepted" : "rejected", Escape(Str(e, "reason")));
}

// The motion's cost curve (primary term solid, weighted total dashed) as an inline SVG, each
// curve scaled to its own maximum so both show their shape; "" when the result holds none.
std::string CostCurveSvg(const json& curve) {
  if (!curve.is_array() || curve.size() < 2) return "";
  constexpr double kW = 420, kH = 110, kPad = 4;
  double t_max = 0, p_max = 0, c_max = 0;
  for (const auto& s : curve) {
    if (!s.is_array() || s.size() < 3 || !s[0].is_number() || !s[1].is_number() || !s[2].is_number()) {
      return "";
    }
    t_max = std::max(t_max, s[0].get<double>());
    p_max = std::max(p_max, s[1].get<double>());
    c_max = std::max(c_max, s[2].get<double>());
  }
  auto line = [&](int column, double max) {
    std::string points;
    for (const auto& s : curve) {
      const double x = kPad + (kW - 2 * kPad) * (t_max > 0 ? s[0].get<double>() / t_max : 0);
      const double y = kH - kPad - (kH - 2 * kPad) * (max > 0 ? s[column].get<double>() / max : 0);
      points += fmt::format("{:.1f},{:.1f} ", x, y);
    }
    return points;
  };
  return fmt::format(
      "<figure class=\"curve\"><svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{0}\" height=\"{1}\" "
      "viewBox=\"0 0 {0} {1}\" role=\"img\"><rect width=\"{0}\" height=\"{1}\" fill=\"#fafafc\" "
      "stroke=\"#ccc\"/><polyline fill=\"none\" stroke=\"#2a5db0\" stroke-width=\"1.5\" points=\"{2}\"/>"
      "<polyline fill=\"none\" stroke=\"#b05a2a\" stroke-dasharray=\"4 3\" points=\"{3}\"/></svg>"
      "<figcaption class=\"small\">cost over {4:.1f} s simulated: primary term (solid, max {5:.3g}), "
      "weighted total (dashed, max {6:.3g})</figcaption></figure>\n",
      kW, kH, line(1, p_max), line(2, c_max), t_max, p_max, c_max);
}

constexpr const char* kStyle = R"(body{font:15px/1.45 sans-serif;max-width:1100px;margin:2em auto;color:#222}
h1{font-size:1.4em}section{margin-left:calc(var(--depth,0)*2em);border-left:3px solid #ccd;padding:.2em 1em;margin-top:.6em}
pre{background:#f4f4f8;padding:.6em;overflow-x:auto}.ok{color:#17622a}.bad{color:#a01818}
table{border-collapse:collapse}td,th{border:1px solid #ccc;padding:.2em .5em;text-align:left}
img{max-width:min(100%,640px);border:1px solid #ccc}video{max-width:min(100%,640px)}
figure{margin:.4em 0}.small{color:#666;font-size:.9em})";

}  // namespace

std::string HtmlEscape(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '&': out += "&amp;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string RunPageHtml(const fs::path& run_dir) {
  std::ifstream in(run_dir / "trace.jsonl");
  if (!in) throw InputError("'" + run_dir.string() + "' holds no trace.jsonl");
  std::vector<json> events;
  for (std::string line; std::getline(in, line);) {
    json e = json::parse(line, nullptr, false);
    if (!e.is_discarded() && e.is_object()) events.push_back(std::move(e));
  }
  json config, end, result;
  for (const auto& e : events) {
    const std::string kind = e.value("event", "");
    if (kind == "config") config = e;
    if (kind == "run_end") end = e;
    if (kind == "task_result") result = e;
  }
  std::string body;
  std::string last_image;
  int depth = 0;  // of the latest event that says it: everything after it is indented so
  for (const auto& e : events) {
    const std::string kind = e.value("event", "");
    if (e.contains("depth")) depth = e.value("depth", 0);
    // A replanning stage's own work is one level deeper than the failed step.
    if (kind == "replan") ++depth;
    auto section = [&](const std::string& inner) {
      body += fmt::format("<section style=\"--depth:{}\">\n{}</section>\n", depth, inner);
    };
    if (kind == "image") {
      last_image = Str(e, "file");
      if (Str(e, "why") == "start" && !last_image.empty()) {
        body += fmt::format("<p>What the camera saw at the start:</p><img src=\"{}\" alt=\"start\">\n",
                            Escape(last_image));
      }
    } else if (kind == "objects_seen") {
      body += fmt::format("<p class=\"small\">seen: {}<br>facts: {}</p>\n", Escape(Str(e, "objects")),
                          Escape(Str(e, "facts")));
    } else if (kind == "plan") {
      std::string items;
      for (const auto& s : e.value("subtasks", json::array())) items += "<li>" + Escape(s.get<std::string>()) + "</li>";
      section(fmt::format("<h3>Plan for “{}”</h3><ol>{}</ol>\n", Escape(Str(e, "task")), items));
    } else if (kind == "plan_verdict" || kind == "program_verdict" || kind == "diagnosis_verdict") {
      section(Verdict(e));
    } else if (kind == "subtask") {
      section(fmt::format("<h3>Subtask: {}</h3>\n", Escape(Str(e, "subtask"))));
    } else if (kind == "program") {
      section(e.value("valid", false)
                  ? fmt::format("<pre>{}</pre>\n", Escape(Str(e, "program")))
                  : fmt::format("<p class=\"bad\">no valid program: {}</p>\n", Escape(Str(e, "errors"))));
    } else if (kind == "motion") {
      const json& r = e.value("result", json::object());
      std::string rows;
      for (const auto& t : r.value("terms", json::array())) {
        rows += fmt::format("<tr><td>{}{}</td><td>{:.3f}</td><td>{:.3f}</td></tr>",
                            Escape(t.value("label", "")), t.value("primary", false) ? " (primary)" : "",
                            t.value("start_cost", 0.0), t.value("end_cost", 0.0));
      }
      section(fmt::format(
          "<p class=\"{}\">motion: {}</p><table><tr><th>term</th><th>cost before</th><th>after</th></tr>{}</table>\n{}",
          r.value("success", false) ? "ok" : "bad", Escape(Str(e, "summary")), rows,
          CostCurveSvg(r.value("cost_curve", json::array()))));
    } else if (kind == "replan") {
      body += fmt::format("<section style=\"--depth:{}\">\n<h3>Replan {} of “{}”</h3>\n</section>\n",
                          depth - 1, Str(e, "stage"), Escape(Str(e, "subtask")));
    } else if (kind == "consensus") {
      std::string variants;
      for (const auto& v : e.value("variant_answers", json::array())) variants += "<li>" + Escape(v.get<std::string>()) + "</li>";
      section(fmt::format(
          "<p><b>Q:</b> {}<br><b>A:</b> {} <span class=\"small\">({} of {} views agree)</span></p>"
          "<details><summary>each view's answer</summary><ol>{}</ol></details>\n",
          Escape(Str(e, "question")), Escape(Str(e, "answer")), Str(e, "agreeing_variants"),
          Str(e, "variants"), variants));
    } else if (kind == "questions" && !last_image.empty()) {
      section(fmt::format("<img src=\"{}\" alt=\"what the perceiver looked at\">\n", Escape(last_image)));
    } else if (kind == "goal_check") {
      section(fmt::format("<p class=\"small\">goal check after “{}”:</p>{}", Escape(Str(e, "after")), Verdict(e)));
    } else if (kind == "step_check") {
      section(fmt::format("<p class=\"small\">nothing left to plan for “{}”; is it done?</p>{}",
                          Escape(Str(e, "task")), Verdict(e)));
    } else if (kind == "goal_confirmation") {
      body += fmt::format("<h3>Goal check</h3>{}", Verdict(e));
    } else if (kind == "no_plan") {
      section(fmt::format("<p class=\"bad\">no plan for “{}”</p>\n", Escape(Str(e, "task"))));
    } else if (kind == "interrupted" || kind == "limit_reached") {
      body += fmt::format("<p class=\"bad\">{}: {}</p>\n", kind, Escape(Str(e, "reason")));
    }
  }
  std::string video;
  for (const auto& f : fs::directory_iterator(run_dir)) {
    if (f.path().extension() == ".mp4") {
      video = fmt::format("<video controls src=\"{}\"></video>\n", Escape(f.path().filename().string()));
      break;
    }
  }
  const bool judged = !result.is_null() && result.value("judged_by", "") == "task predicate";
  const std::string outcome =
      result.is_null() ? "not finished"
                       : fmt::format("{} ({})", result.value("task_success", false) ? "success" : "failure",
                                     judged ? "by the task's predicate" : "the agent's own verdict");
  return fmt::format(
      "<!doctype html>\n<html><head><meta charset=\"utf-8\"><title>{} — {}</title><style>{}</style></head>\n"
      "<body>\n<h1>{}</h1>\n<p>task <b>{}</b>, seed {}, method {}, roles {} — <b class=\"{}\">{}</b>; the "
      "agent believed: {}</p>\n<p class=\"small\">subtasks {}, replans {}, motion calls {}, role calls {}, "
      "wall time {:.0f} s</p>\n{}{}</body></html>\n",
      Escape(Str(config, "task")), Escape(Str(config, "instruction")), kStyle,
      Escape(Str(config, "instruction")), Escape(Str(config, "task")), Str(config, "seed"),
      Escape(Str(config, "method")), Escape(Str(config, "llm")),
      !result.is_null() && result.value("task_success", false) ? "ok" : "bad", outcome,
      end.is_null() ? "?" : (end.value("agent_success", false) ? "success" : "failure"),
      Str(end, "subtasks"), Str(end, "replans"), Str(end, "motion_calls"), Str(end, "model_calls"),
      end.is_null() ? 0.0 : end.value("wall_time_s", 0.0), video, body);
}

fs::path WriteRunPage(const fs::path& run_dir) {
  const std::string html = RunPageHtml(run_dir);
  const fs::path out = run_dir / "report.html";
  std::ofstream(out) << html;
  return out;
}

}  // namespace replan
