// Text repairs and escapes shared by every report.
#include <openssl/evp.h>

#include <algorithm>
#include <cstdint>

#include "report/report.h"
#include "report/report_internal.h"

namespace gfx::grade {

namespace {

constexpr std::string_view replacement_char = "\xEF\xBF\xBD";  // U+FFFD in UTF-8

bool in_range(unsigned char c, unsigned char lo, unsigned char hi) { return c >= lo && c <= hi; }

}  // namespace

namespace detail {

// One code point at text[pos], per the Unicode standard's table of
// well-formed UTF-8 (Table 3-7). On malformed input `length` is the maximal
// subpart (at least 1), which becomes one U+FFFD: the replacement practice
// the standard recommends, so that one bad byte never swallows good ones.
Decoded decode_utf8(std::string_view text, std::size_t pos) {
    const auto byte = [&](std::size_t i) -> unsigned char {
        return pos + i < text.size() ? static_cast<unsigned char>(text[pos + i]) : 0;
    };
    const unsigned char b0 = byte(0);
    if (b0 < 0x80) return {b0, 1, true};
    int need = 0;
    unsigned char lo = 0x80, hi = 0xBF;  // the range of the second byte
    std::uint32_t cp = 0;
    if (in_range(b0, 0xC2, 0xDF)) {
        need = 1;
        cp = b0 & 0x1Fu;
    } else if (in_range(b0, 0xE0, 0xEF)) {
        need = 2;
        cp = b0 & 0x0Fu;
        if (b0 == 0xE0) lo = 0xA0;  // overlong
        if (b0 == 0xED) hi = 0x9F;  // surrogates
    } else if (in_range(b0, 0xF0, 0xF4)) {
        need = 3;
        cp = b0 & 0x07u;
        if (b0 == 0xF0) lo = 0x90;  // overlong
        if (b0 == 0xF4) hi = 0x8F;  // over U+10FFFF
    } else {
        return {0xFFFD, 1, false};
    }
    std::size_t length = 1;
    for (int i = 1; i <= need; ++i) {
        if (pos + static_cast<std::size_t>(i) >= text.size()) return {0xFFFD, length, false};
        const unsigned char b = byte(static_cast<std::size_t>(i));
        const bool ok = i == 1 ? in_range(b, lo, hi) : in_range(b, 0x80, 0xBF);
        if (!ok) return {0xFFFD, length, false};
        cp = (cp << 6) | (b & 0x3Fu);
        ++length;
    }
    return {cp, length, true};
}

void append_utf8(std::string& out, std::uint32_t cp) {
    if (cp < 0x80) {
        out += static_cast<char>(cp);
    } else if (cp < 0x800) {
        out += static_cast<char>(0xC0 | (cp >> 6));
        out += static_cast<char>(0x80 | (cp & 0x3F));
    } else if (cp < 0x10000) {
        out += static_cast<char>(0xE0 | (cp >> 12));
        out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
        out += static_cast<char>(0x80 | (cp & 0x3F));
    } else {
        out += static_cast<char>(0xF0 | (cp >> 18));
        out += static_cast<char>(0x80 | ((cp >> 12) & 0x3F));
        out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
        out += static_cast<char>(0x80 | (cp & 0x3F));
    }
}

bool bidi_control(std::uint32_t cp) {
    // Unicode's explicit directional formatting characters (UAX #9: the
    // embeddings and overrides U+202A-U+202E, the isolates U+2066-U+2069)
    // and the implicit marks (LRM, RLM, ALM): in student text they reorder
    // what a report shows (a name or a message that reads otherwise than it is).
    return (cp >= 0x202A && cp <= 0x202E) || (cp >= 0x2066 && cp <= 0x2069) || cp == 0x200E ||
           cp == 0x200F || cp == 0x061C;
}

bool xml_allowed(std::uint32_t cp) {
    // XML 1.0, production [2] Char.
    return cp == 0x9 || cp == 0xA || cp == 0xD || (cp >= 0x20 && cp <= 0xD7FF) ||
           (cp >= 0xE000 && cp <= 0xFFFD) || (cp >= 0x10000 && cp <= 0x10FFFF);
}

std::string terminal_safe(std::string_view text) {
    std::string out;
    out.reserve(text.size());
    for (std::size_t pos = 0; pos < text.size();) {
        const Decoded d = decode_utf8(text, pos);
        pos += d.length;
        // C0, DEL and C1 controls would let student output move the cursor,
        // recolour or retitle the instructor's terminal.
        if (!d.valid || d.cp < 0x20 || (d.cp >= 0x7F && d.cp <= 0x9F) || bidi_control(d.cp)) {
            out += d.cp == '\t' || d.cp == '\n' || d.cp == '\r' ? std::string_view(" ")
                                                                : replacement_char;
        } else {
            append_utf8(out, d.cp);
        }
    }
    return out;
}

}  // namespace detail

std::string terminal_lines(std::string_view text) {
    std::string out;
    for (std::size_t at = 0; at <= text.size();) {
        const std::size_t end = std::min(text.find('\n', at), text.size());
        out += detail::terminal_safe(text.substr(at, end - at));
        if (end < text.size()) out += '\n';
        at = end + 1;
    }
    return out;
}

namespace detail {

std::size_t display_width(std::string_view text) {
    std::size_t width = 0;
    for (std::size_t pos = 0; pos < text.size();) {
        const Decoded d = decode_utf8(text, pos);
        pos += d.length;
        ++width;  // one column per code point: case names and numbers are ASCII
    }
    return width;
}

}  // namespace detail

std::optional<Verdict> verdict_from_name(std::string_view name) {
    for (Verdict v : all_verdicts)
        if (name == verdict_name(v)) return v;
    return std::nullopt;
}

std::string sanitize_utf8(std::string_view text) {
    std::string out;
    out.reserve(text.size());
    for (std::size_t pos = 0; pos < text.size();) {
        const detail::Decoded d = detail::decode_utf8(text, pos);
        if (d.valid && !detail::bidi_control(d.cp))
            out.append(text.substr(pos, d.length));
        else
            out += replacement_char;
        pos += d.length;
    }
    return out;
}

namespace {

enum class Markup { xml, xml_text, html };

std::string markup_escape(std::string_view text, Markup markup) {
    std::string out;
    out.reserve(text.size() + text.size() / 8);
    for (std::size_t pos = 0; pos < text.size();) {
        const detail::Decoded d = detail::decode_utf8(text, pos);
        pos += d.length;
        if (!d.valid || !detail::xml_allowed(d.cp) || detail::bidi_control(d.cp)) {
            out += replacement_char;
            continue;
        }
        switch (d.cp) {
            case '&':
                out += "&amp;";
                break;
            case '<':
                out += "&lt;";
                break;
            case '>':
                out += "&gt;";
                break;  // not required, but "]]>" in text is an error
            case '"':
                out += "&quot;";
                break;
            case '\'':
                out += markup == Markup::html ? "&#39;" : "&apos;";
                break;
            // As references, so that attribute-value normalisation keeps them
            // and a bare CR is not folded into LF.
            case '\t':
                out += markup == Markup::xml ? "&#9;" : "\t";
                break;
            case '\n':
                out += markup == Markup::xml ? "&#10;" : "\n";
                break;
            case '\r':
                out += "&#13;";
                break;
            default:
                detail::append_utf8(out, d.cp);
        }
    }
    return out;
}

}  // namespace

std::string xml_escape(std::string_view text) { return markup_escape(text, Markup::xml); }

std::string detail::xml_text(std::string_view text) {
    return markup_escape(text, Markup::xml_text);
}

std::string html_escape(std::string_view text) { return markup_escape(text, Markup::html); }

std::string base64_encode(std::string_view bytes) {
    // OpenSSL's encoder (libcrypto, linked for SHA-256 already): four
    // characters per three bytes, padded, no line breaks. It takes an int
    // length, hence the chunks (a multiple of three bytes each).
    constexpr std::size_t chunk = std::size_t(3) << 20;
    std::string out(4 * ((bytes.size() + 2) / 3) + 1, '\0');  // + EVP's NUL
    std::size_t written = 0;
    for (std::size_t at = 0; at < bytes.size(); at += chunk) {
        const std::size_t n = std::min(chunk, bytes.size() - at);
        written += static_cast<std::size_t>(
            EVP_EncodeBlock(reinterpret_cast<unsigned char*>(out.data() + written),
                            reinterpret_cast<const unsigned char*>(bytes.data() + at), static_cast<int>(n)));
    }
    out.resize(written);
    return out;
}

}  // namespace gfx::grade
