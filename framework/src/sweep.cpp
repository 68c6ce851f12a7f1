#include <gfx/sweep.h>

#include <gfx/error.h>
#include <gfx/files.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

namespace gfx {
namespace {

// Shortest of %g's forms that keeps 4 significant digits; "nan"/"inf" as is.
std::string number(double v) {
    if (std::isnan(v)) return "nan";
    if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.4g", v);
    return buf;
}

std::string csv_field(const std::string& s) {
    if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
    std::string out = "\"";
    for (char c : s) {
        if (c == '"') out += '"';
        out += c;
    }
    return out + "\"";
}

std::string markdown_cell(const std::string& s) {
    std::string out;
    for (char c : s) {
        if (c == '|') out += "\\|";
        else if (c == '\n' || c == '\r') out += ' ';
        else out += c;
    }
    return out;
}

std::string xml(const std::string& s) {
    std::string out;
    for (char c : s) {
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

// Series in the order they first appear.
std::vector<std::string> series_names(const SweepTable& table) {
    std::vector<std::string> names;
    for (const SweepRow& r : table.rows)
        if (std::find(names.begin(), names.end(), r.series) == names.end()) names.push_back(r.series);
    return names;
}

// One plot axis: linear, or logarithmic where the positive values span a
// decade or more (an error falling as a power of the time is a straight line
// there). Values <= 0 on a log axis are drawn on its lower edge.
struct Axis {
    bool log = false;
    double lo = 0, hi = 1;  // in axis units (log10 of the value when log)
    bool clamped = false;   // some value was <= 0 on a log axis

    static Axis fit(const std::vector<double>& values) {
        Axis a;
        double vmin = INFINITY, vmax = -INFINITY, pmin = INFINITY, pmax = -INFINITY;
        for (double v : values) {
            vmin = std::min(vmin, v);
            vmax = std::max(vmax, v);
            if (v > 0) {
                pmin = std::min(pmin, v);
                pmax = std::max(pmax, v);
            }
        }
        if (values.empty()) return a;
        if (pmin < INFINITY && pmax / pmin >= 10) {
            a.log = true;
            // A little room past the extreme points, so none sits on the frame.
            a.lo = std::floor(std::log10(pmin) - 0.05);
            a.hi = std::ceil(std::log10(pmax) + 0.05);
            if (a.hi <= a.lo) a.hi = a.lo + 1;
            a.clamped = vmin <= 0;
            return a;
        }
        a.lo = std::min(0.0, vmin);
        a.hi = vmax > a.lo ? vmax * 1.05 : a.lo + 1;
        return a;
    }
    // Position in [0, 1] along the axis.
    double unit(double v) const {
        double u = log ? (v > 0 ? std::log10(v) : lo) : v;
        return std::clamp((u - lo) / (hi - lo), 0.0, 1.0);
    }
    // Tick values: the decades of a log axis; 1, 2 or 5 times a power of ten
    // on a linear one, about five of them.
    std::vector<double> ticks() const {
        std::vector<double> t;
        if (log) {
            for (double e = lo; e <= hi + 1e-9; e += 1) t.push_back(std::pow(10.0, e));
            return t;
        }
        double raw = (hi - lo) / 5, mag = std::pow(10.0, std::floor(std::log10(raw)));
        double step = mag * (raw / mag < 1.5 ? 1 : raw / mag < 3.5 ? 2 : raw / mag < 7.5 ? 5 : 10);
        for (double v = std::ceil(lo / step) * step; v <= hi + step * 1e-9; v += step)
            t.push_back(std::abs(v) < step * 1e-9 ? 0.0 : v);
        return t;
    }
};

const char* const palette[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd",
                               "#ff7f0e", "#17becf", "#8c564b", "#e377c2"};

}  // namespace

std::string sweep_csv(const SweepTable& table) {
    std::string out = "series,label,setting,error,time_ms\n";
    for (const SweepRow& r : table.rows)
        out += csv_field(r.series) + "," + csv_field(r.label) + "," + number(r.setting) + "," +
               number(r.error) + "," + number(r.time_ms) + "\n";
    return out;
}

std::string sweep_markdown(const SweepTable& table) {
    std::string out;
    if (!table.title.empty()) out += "### " + markdown_cell(table.title) + "\n\n";
    out += "| series | setting | " + markdown_cell(table.error_name) + " | time (ms) |\n";
    out += "|---|---|---:|---:|\n";
    for (const std::string& s : series_names(table))
        for (const SweepRow& r : table.rows)
            if (r.series == s)
                out += "| " + markdown_cell(r.series) + " | " + markdown_cell(r.label) + " | " +
                       number(r.error) + " | " + number(r.time_ms) + " |\n";
    return out;
}

std::string sweep_svg(const SweepTable& table) {
    const double width = 760, height = 500;
    const double left = 80, right = 200, top = 44, bottom = 60;  // margins; legend on the right
    const double pw = width - left - right, ph = height - top - bottom;

    std::vector<const SweepRow*> points;
    std::vector<double> xs, ys;
    for (const SweepRow& r : table.rows) {
        if (!std::isfinite(r.error) || !std::isfinite(r.time_ms)) continue;
        points.push_back(&r);
        xs.push_back(r.time_ms);
        ys.push_back(r.error);
    }
    const Axis ax = Axis::fit(xs), ay = Axis::fit(ys);
    auto px = [&](double v) { return left + ax.unit(v) * pw; };
    auto py = [&](double v) { return top + (1 - ay.unit(v)) * ph; };

    std::ostringstream s;
    s << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << width << "\" height=\"" << height
      << "\" viewBox=\"0 0 " << width << " " << height << "\" font-family=\"sans-serif\" font-size=\"12\">\n";
    s << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
    s << "<text x=\"" << left + pw / 2 << "\" y=\"24\" text-anchor=\"middle\" font-size=\"15\">"
      << xml(table.title) << "</text>\n";
    // Grid and ticks.
    for (double t : ax.ticks()) {
        double x = px(t);
        s << "<line x1=\"" << x << "\" y1=\"" << top << "\" x2=\"" << x << "\" y2=\"" << top + ph
          << "\" stroke=\"#ddd\"/>\n";
        s << "<text x=\"" << x << "\" y=\"" << top + ph + 16 << "\" text-anchor=\"middle\">" << number(t)
          << "</text>\n";
    }
    for (double t : ay.ticks()) {
        double y = py(t);
        s << "<line x1=\"" << left << "\" y1=\"" << y << "\" x2=\"" << left + pw << "\" y2=\"" << y
          << "\" stroke=\"#ddd\"/>\n";
        s << "<text x=\"" << left - 6 << "\" y=\"" << y + 4 << "\" text-anchor=\"end\">" << number(t)
          << "</text>\n";
    }
    s << "<rect x=\"" << left << "\" y=\"" << top << "\" width=\"" << pw << "\" height=\"" << ph
      << "\" fill=\"none\" stroke=\"black\"/>\n";
    s << "<text x=\"" << left + pw / 2 << "\" y=\"" << height - 18 << "\" text-anchor=\"middle\">time (ms)"
      << (ax.log ? ", log scale" : "") << "</text>\n";
    s << "<text transform=\"translate(18 " << top + ph / 2 << ") rotate(-90)\" text-anchor=\"middle\">"
      << xml(table.error_name) << (ay.log ? ", log scale" : "") << "</text>\n";
    if (ax.clamped || ay.clamped)
        s << "<text x=\"" << left << "\" y=\"" << height - 4 << "\" font-size=\"10\">"
          << "values &lt;= 0 are drawn on the lower edge of a log axis</text>\n";

    // One polyline per series, in the order its rows were measured, a dot and
    // the setting's label at each point.
    const std::vector<std::string> names = series_names(table);
    for (std::size_t i = 0; i < names.size(); ++i) {
        const char* colour = palette[i % (sizeof palette / sizeof *palette)];
        std::string line;
        for (const SweepRow* r : points)
            if (r->series == names[i]) line += number(px(r->time_ms)) + "," + number(py(r->error)) + " ";
        s << "<g>\n";
        if (!line.empty())
            s << "<polyline points=\"" << line << "\" fill=\"none\" stroke=\"" << colour
              << "\" stroke-width=\"1.5\"/>\n";
        for (const SweepRow* r : points) {
            if (r->series != names[i]) continue;
            double x = px(r->time_ms), y = py(r->error);
            s << "<circle cx=\"" << x << "\" cy=\"" << y << "\" r=\"3.5\" fill=\"" << colour << "\"><title>"
              << xml(r->series + " " + r->label + ": " + number(r->error) + " at " + number(r->time_ms) +
                     " ms")
              << "</title></circle>\n";
            s << "<text x=\"" << x + 5 << "\" y=\"" << y - 5 << "\" font-size=\"9\" fill=\"" << colour << "\">"
              << xml(r->label) << "</text>\n";
        }
        double ly = top + 10 + 18 * static_cast<double>(i);
        s << "<line x1=\"" << left + pw + 14 << "\" y1=\"" << ly << "\" x2=\"" << left + pw + 34 << "\" y2=\""
          << ly << "\" stroke=\"" << colour << "\" stroke-width=\"3\"/>\n";
        s << "<text x=\"" << left + pw + 40 << "\" y=\"" << ly + 4 << "\">" << xml(names[i]) << "</text>\n";
        s << "</g>\n";
    }
    s << "</svg>\n";
    return s.str();
}

void write_sweep(const std::filesystem::path& dir, const SweepTable& table) {
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (ec || !std::filesystem::is_directory(dir))
        throw InputError("--sweep " + dir.string() + ": cannot create the folder" +
                         (ec ? " (" + ec.message() + ")" : std::string()));
    const std::pair<const char*, std::string> files[] = {
        {"sweep.csv", sweep_csv(table)}, {"sweep.md", sweep_markdown(table)}, {"sweep.svg", sweep_svg(table)}};
    // A pair rather than a structured binding: Clang 14 cannot capture
    // bindings in a lambda (a C++20 rule it does not implement yet).
    for (const auto& file : files) {
        const std::string& text = file.second;
        std::filesystem::path path = dir / file.first;
        write_atomically(path, [&](const std::filesystem::path& tmp) {
            std::ofstream f(tmp, std::ios::binary);
            f << text;
            f.close();
            if (!f) throw InputError(path.string() + ": cannot write");
        });
    }
}

double rms_error(const ImageRgbF& a, const ImageRgbF& b) {
    if (a.width() != b.width() || a.height() != b.height())
        throw InputError("rms_error: images of different sizes");
    if (a.pixels().empty()) return 0;
    double sum = 0;
    for (std::size_t i = 0; i < a.pixels().size(); ++i)
        for (int c = 0; c < 3; ++c) {
            double d = static_cast<double>(a.pixels()[i][c]) - static_cast<double>(b.pixels()[i][c]);
            sum += d * d;
        }
    return std::sqrt(sum / (3.0 * static_cast<double>(a.pixels().size())));
}

double median_time_ms(const std::function<void()>& work, int runs) {
    std::vector<double> ms;
    for (int i = 0; i < std::max(1, runs); ++i) {
        auto start = std::chrono::steady_clock::now();
        work();
        ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
    }
    std::sort(ms.begin(), ms.end());
    return ms[ms.size() / 2];
}

}  // namespace gfx
