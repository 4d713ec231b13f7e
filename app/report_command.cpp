// `oitref report` (report_command.h): results documents read and checked, their images found
// and embedded as data URIs, the page's tables, plots and viewers written as one HTML file.
#include "report_command.h"

#include "atomic_file.h"
#include "exit_status.h"
#include "printf.h"
#include "report_assets.h"
#include "results_document.h"
#include "scenes/image_file.h"
#include "sha256.h"
#include "svg_plot.h"
#include "validate_results.h"

#include "scenes/input_file.h"
#include "scenes/scene_error.h"

#include <cstdint>
#include <map>
#include <ostream>

namespace oitref {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

template <class Bytes> std::string base64(const Bytes& bytes) {
    static const char* const kDigits =
        "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    out.reserve((bytes.size() + 2) / 3 * 4);
    for (std::size_t i = 0; i < bytes.size(); i += 3) {
        const std::size_t n = std::min<std::size_t>(3, bytes.size() - i);
        std::uint32_t v = 0;
        for (std::size_t k = 0; k < 3; ++k) v = v << 8 | (k < n ? std::uint8_t(bytes[i + k]) : 0u);
        for (std::size_t k = 0; k < 4; ++k) out += k <= n ? kDigits[v >> (18 - 6 * k) & 63] : '=';
    }
    return out;
}

// A figure, or 0 for a null (a figure that does not apply). Throws std::invalid_argument for
// anything else, which runReport reports with the file's name.
double number(const json& v) {
    try {
        return v.is_null() ? 0.0 : figureValue(v);
    } catch (const InputError& e) {
        throw std::invalid_argument(e.what());
    }
}

std::string fixed(const json& v, const char* format) {
    if (v.is_null()) return "-";
    const double d = number(v);
    return std::isfinite(d) ? strprintf(format, d) : (std::isnan(d) ? "nan" : "inf");
}

// One results document and where its images are.
struct Results {
    fs::path file;
    json doc;
    std::optional<std::string> out;  // the output folder as the document names it, if any
};

// The data URI of a PNG that a document names, or "" when it names none. The file is one named
// inside the document: it must lie beside it (scenes/input_file.h), and be a PNG.
std::string imageUri(const Results& r, const json& files, const char* role) {
    if (!r.out || !files.contains(role)) return "";
    const std::string name = files.at(role).get<std::string>();
    const std::string where = r.file.string() + ": the " + role + " image " + name;
    const std::string key = r.file.string() + ": files." + role;
    std::string bytes;
    try {
        bytes = readInputFile(
            resolveReference(r.file, (fs::path(*r.out) / name).string(), "image", key), "image");
    } catch (const SceneError& e) {
        const std::string m = e.what();
        throw InputError(m.rfind(key, 0) == 0 ? m : key + ": " + m);
    }
    const char* format = imageFormatOf(bytes);
    if (!format || std::string_view(format) != "png")
        throw InputError(where + " is not a PNG image: the report embeds only PNG images");
    return "data:image/png;base64," + base64(bytes);
}

// Per role, the URIs of every frame, for the page's script.
json frameUris(const Results& r, const json& frames, const std::vector<const char*>& roles) {
    json out = json::object();
    for (const char* role : roles) {
        json list = json::array();
        for (const json& f : frames) list.push_back(imageUri(r, f.at("files"), role));
        out[role] = std::move(list);
    }
    return out;
}

std::string errorTable(const json& doc) {
    std::string html =
        "<table class=\"errors\"><thead><tr><th>strategy</th><th>class</th><th>max abs</th>"
        "<th>mean abs</th><th>RMSE</th><th>PSNR</th><th>&gt; 1/255</th><th>SSIM</th>"
        "<th>FLIP</th><th>over bound</th><th>ms</th><th>B/pixel</th><th>popping</th>"
        "<th>result</th></tr></thead><tbody>\n";
    for (const json& s : doc.at("strategies")) {
        const json& f = s.at("frames").at(0);
        const json& e = f.at("error");
        const std::string result = escapeHtml(s.at("result"));
        html += strprintf(
            "<tr class=\"%s\"><td><code>%s</code></td><td>%s</td><td>%s</td><td>%s</td>"
            "<td>%s</td><td>%s</td><td>%s %%</td><td>%s</td><td>%s</td><td>%s</td><td>%s</td>"
            "<td>%s</td><td>%s</td><td class=\"%s\">%s</td></tr>\n",
            result.c_str(), escapeHtml(s.at("id")).c_str(), escapeHtml(s.at("class")).c_str(),
            fixed(e.at("max_abs"), "%.3g").c_str(), fixed(e.at("mean_abs"), "%.3g").c_str(),
            fixed(e.at("rmse"), "%.3g").c_str(), fixed(e.at("psnr"), "%.2f").c_str(),
            strprintf("%.2f", 100.0 * number(e["share_over_8bit"])).c_str(),
            f.at("ssim").is_null() ? "-" : fixed(f.at("ssim").at("luminance"), "%.4f").c_str(),
            fixed(f.at("flip"), "%.4f").c_str(),
            s.at("tolerance_class").at("kind") == "approximate"
                ? "-"
                : std::to_string(f.at("verdict").at("over_bound").get<std::uint64_t>()).c_str(),
            fixed(f.at("ms"), "%.2f").c_str(), fixed(f.at("bytes_per_pixel"), "%.0f").c_str(),
            fixed(s.at("popping").at("max"), "%.3g").c_str(), result.c_str(), result.c_str());
    }
    for (const json& i : doc.at("images")) {
        const json& e = i.at("error");
        const std::string result = escapeHtml(i.at("result"));
        html += strprintf(
            "<tr class=\"%s\"><td><code>%s</code></td><td>image</td><td>%s</td>"
            "<td>%s</td><td>%s</td><td>%s</td><td>%s %%</td><td>%s</td><td>%s</td>"
            "<td>%llu</td><td>-</td><td>-</td><td>-</td><td class=\"%s\">%s</td>"
            "</tr>\n",
            result.c_str(), escapeHtml(i.at("name")).c_str(),
            fixed(e.at("max_abs"), "%.3g").c_str(), fixed(e.at("mean_abs"), "%.3g").c_str(),
            fixed(e.at("rmse"), "%.3g").c_str(), fixed(e.at("psnr"), "%.2f").c_str(),
            strprintf("%.2f", 100.0 * number(e["share_over_8bit"])).c_str(),
            i.at("ssim").is_null() ? "-" : fixed(i.at("ssim").at("luminance"), "%.4f").c_str(),
            fixed(i.at("flip"), "%.4f").c_str(),
            (unsigned long long)e.at("pixels_over_tolerance").get<std::uint64_t>(), result.c_str(),
            result.c_str());
    }
    return html + "</tbody></table>\n";
}

// Error against time and against memory, a point per strategy (frame 0) coloured by class;
// for a camera path, the error of every strategy per frame (its popping).
std::string plots(const json& doc) {
    std::vector<PlotPoint> time, memory, frames;
    for (const json& s : doc.at("strategies")) {
        const json& f = s.at("frames").at(0);
        const double error = number(f.at("error").at("mean_abs"));
        const std::string id = s.at("id"), kind = s.at("tolerance_class").at("kind");
        time.push_back(
            {number(f.at("ms")), error,
             strprintf("%s: mean abs %.3g, %.2f ms", id.c_str(), error, number(f.at("ms"))), kind});
        memory.push_back({number(f.at("bytes_per_pixel")), error,
                          strprintf("%s: mean abs %.3g, %.0f B/pixel", id.c_str(), error,
                                    number(f.at("bytes_per_pixel"))),
                          kind});
        for (const json& fr : s.at("frames"))
            frames.push_back(
                {double(fr.at("frame").get<int>() + 1), number(fr.at("error").at("mean_abs")),
                 strprintf("%s frame %d: mean abs %.3g", id.c_str(), fr.at("frame").get<int>(),
                           number(fr.at("error").at("mean_abs"))),
                 id});
    }
    std::string html = "<div class=\"plots\">\n";
    html += svgPlot({"plot-time", "Error against time", "frame time (ms)", "mean abs error"}, time);
    html += svgPlot({"plot-memory", "Error against memory", "bytes per pixel", "mean abs error"},
                    memory);
    if (doc.at("scene").at("frames").get<int>() > 1) {
        PlotSpec spec{"plot-frames", "Error per frame (popping)", "frame + 1", "mean abs error"};
        spec.xFloor = 1;
        spec.lines = true;
        html += svgPlot(spec, frames);
    }
    return html + "</div>\n";
}

std::string viewer(const Results& r) {
    const json& doc = r.doc;
    if (!r.out) return "<p class=\"note\">No images: this run of validate had no --out.</p>\n";
    json data = {{"truth", frameUris(r, doc.at("truth"), {"image", "depth_complexity"})},
                 {"first_frame", doc.at("scene").at("first_frame")},
                 {"strategies", json::array()}};
    for (const json& s : doc.at("strategies")) {
        json entry = frameUris(r, s.at("frames"), {"image", "error", "ssim", "flip"});
        entry["id"] = s.at("id");
        data.at("strategies").push_back(std::move(entry));
    }
    if (doc.at("strategies").empty())
        return "<p class=\"note\">No strategy was validated in this run.</p>\n";
    const int frames = doc.at("scene").at("frames");
    const int width = doc.at("scene").at("width"), height = doc.at("scene").at("height");
    std::string options;
    for (const json& s : doc.at("strategies"))
        options += strprintf("<option value=\"%s\">%s</option>", escapeHtml(s.at("id")).c_str(),
                             escapeHtml(s.at("id")).c_str());
    // Inside a script element, "</script" ends it and "<!--" starts an escape in which a later
    // "</script>" does not: no '<' may appear there. In JSON one appears only inside strings
    // (a strategy id read from a document), where \u003c stands for it.
    std::string block;
    for (const char c : data.dump()) block += c == '<' ? std::string("\\u003c") : std::string(1, c);
    std::string html = strprintf("<script type=\"application/json\" class=\"images\">%s</script>\n",
                                 block.c_str());
    html += "<div class=\"controls\"><label>strategy <select class=\"pick\">" + options +
            "</select></label><label>wipe <input class=\"wipe\" type=\"range\" min=\"0\" "
            "max=\"100\" value=\"50\"></label><button class=\"flip\" type=\"button\">flip to the "
            "reference and back</button>";
    if (frames > 1)
        html += strprintf("<label><input class=\"frame\" type=\"range\" min=\"0\" max=\"%d\" "
                          "value=\"0\"> <output class=\"frame\">frame %d</output></label>",
                          frames - 1, doc.at("scene").at("first_frame").get<int>());
    html += "</div>\n<div class=\"viewer\">\n";
    const std::string size = strprintf("width=\"%d\" height=\"%d\"", width, height);
    html += strprintf("<figure><div class=\"compare\"><img class=\"truth\" alt=\"reference\" %s>"
                      "<img class=\"test\" alt=\"strategy\" %s><span class=\"label truth\">"
                      "reference</span><span class=\"label test\"></span>"
                      "</div><figcaption>left of the wipe: the reference; right: the strategy"
                      "</figcaption></figure>\n",
                      size.c_str(), size.c_str());
    html += "<div class=\"maps\">";
    for (const auto& [role, caption] : std::vector<std::pair<const char*, const char*>>{
             {"error", "max channel error (inferno, black 0 to the legend's maximum)"},
             {"ssim", "1 - SSIM of the luminance"},
             {"flip", "FLIP (0 to 1)"},
             {"depth", "depth complexity of the reference"}})
        html += strprintf("<figure><img class=\"map-%s\" alt=\"%s\"><figcaption>%s</figcaption>"
                          "</figure>",
                          role, role, caption);
    html += "</div>\n</div>\n<div class=\"gallery\">\n";
    html += "<figure data-id=\"reference\"><img alt=\"reference\"><figcaption>reference"
            "</figcaption></figure>\n";
    for (const json& s : doc.at("strategies"))
        html += strprintf("<figure data-id=\"%s\"><img alt=\"%s\"><figcaption><code>%s</code> "
                          "%s</figcaption></figure>\n",
                          escapeHtml(s.at("id")).c_str(), escapeHtml(s.at("id")).c_str(),
                          escapeHtml(s.at("id")).c_str(),
                          fixed(s.at("frames").at(0).at("error").at("mean_abs"), "%.2g").c_str());
    return html + "</div>\n";
}

// A scene's summary row and its section: the table, the plots, the viewer and the gallery.
void writeSection(const Results& r, std::size_t k, std::string& summary, std::string& body) {
    const json& doc = r.doc;
    const json& scene = doc.at("scene");
    int failed = 0;
    for (const json& s : doc.at("strategies")) failed += s.at("result") == "fail";
    for (const json& i : doc.at("images")) failed += i.at("result") == "fail";
    const bool pass = doc.at("pass");
    summary += strprintf("<tr class=\"%s\"><td><a href=\"#scene-%zu\"><code>%s</code></a>"
                         "</td><td>%dx%d</td><td>%d</td><td>%zu</td><td>%d</td><td>%zu</td>"
                         "<td class=\"%s\">%s</td></tr>\n",
                         pass ? "pass" : "fail", k, escapeHtml(scene.at("spec")).c_str(),
                         scene.at("width").get<int>(), scene.at("height").get<int>(),
                         scene.at("frames").get<int>(), doc.at("strategies").size(), failed,
                         doc.at("images").size(), pass ? "pass" : "fail", pass ? "pass" : "fail");
    std::string command;
    for (const json& a : doc.at("command")) {
        if (!command.empty()) command += ' ';
        command += a.get<std::string>();
    }
    body += strprintf("<section class=\"scene\" id=\"scene-%zu\">\n<h2><code>%s</code>, %dx%d, "
                      "%d frame%s</h2>\n<p class=\"command\">%s</p>\n<p>oitref %s (%s, %s), "
                      "%d threads; results from <code>%s</code>.</p>\n",
                      k, escapeHtml(scene.at("spec")).c_str(), scene.at("width").get<int>(),
                      scene.at("height").get<int>(), scene.at("frames").get<int>(),
                      scene.at("frames").get<int>() == 1 ? "" : "s", escapeHtml(command).c_str(),
                      escapeHtml(doc.at("build").at("version")).c_str(),
                      escapeHtml(doc.at("build").at("build_type")).c_str(),
                      escapeHtml(doc.at("build").at("compiler")).c_str(),
                      doc.at("options").at("threads").get<int>(),
                      escapeHtml(r.file.filename().string()).c_str());
    body += errorTable(doc) + plots(doc) + viewer(r) + "</section>\n";
}

}  // namespace

int runReport(const ReportCommandOptions& o, std::ostream& out) {
    if (o.results.empty()) throw InputError("report: no results files given");
    checkWritableFile(o.out, "--out");
    for (const fs::path& file : o.results)
        if (sameFile(file, o.out) || normalPath(file) == normalPath(o.out))
            throw InputError("--out " + o.out.string() + " is one of the results files");
    std::vector<Results> all;
    for (const fs::path& file : o.results) {
        Results r{file, readResults(file), std::nullopt};
        if (const auto at = r.doc.find("out"); at != r.doc.end() && !at->is_null()) {
            if (!at->is_string())
                throw InputError(file.string() + ": out: expected a folder's name or null, got " +
                                 at->dump());
            r.out = at->get<std::string>();
        }
        all.push_back(std::move(r));
    }
    std::string body;
    std::string summary = "<table class=\"summary\"><thead><tr><th>scene</th><th>size</th>"
                          "<th>frames</th><th>strategies</th><th>failed</th><th>images</th>"
                          "<th>verdict</th></tr></thead><tbody>\n";
    for (std::size_t k = 0; k < all.size(); ++k) {
        try {
            checkShape(all[k].doc);
            writeSection(all[k], k, summary, body);
        } catch (const InputError&) {
            throw;  // names its file already
        } catch (const std::exception& e) {
            throw InputError(all[k].file.string() +
                             ": not a well-formed results document: " + e.what());
        }
    }
    summary += "</tbody></table>\n";
    // Only the page's own style sheet and script run: the policy names their hashes, so that
    // no element or attribute a results document might smuggle in is styled or run.
    const auto hash = [](const char* text) { return "'sha256-" + base64(sha256(text)) + "'"; };
    const std::string page =
        "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n"
        "<meta http-equiv=\"Content-Security-Policy\" content=\"default-src 'none'; img-src "
        "data:; style-src " +
        hash(kReportCss) + "; script-src " + hash(kReportJs) +
        "; base-uri 'none'; form-action "
        "'none'\">\n<title>" +
        escapeHtml(o.title) + "</title>\n<style>" + kReportCss + "</style></head><body>\n<h1>" +
        escapeHtml(o.title) + "</h1>\n" + summary + body + "<script>" + kReportJs +
        "</script>\n</body></html>\n";
    writeTextFile(o.out, page);
    out << strprintf("wrote %s: %zu result file(s), %.1f MB\n", o.out.c_str(), all.size(),
                     double(page.size()) / 1e6);
    return 0;
}

}  // namespace oitref
