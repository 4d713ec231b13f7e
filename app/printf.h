// printf-style formatting into a std::string (GCC 12 has no <format>), and a library's message
// folded onto one line.
#pragma once

#include <cstdarg>
#include <cstdio>
#include <string>

namespace oitref {

__attribute__((format(printf, 1, 2))) inline std::string strprintf(const char* fmt, ...) {
    va_list args;
    va_start(args, fmt);
    va_list copy;
    va_copy(copy, args);
    const int n = std::vsnprintf(nullptr, 0, fmt, copy);
    va_end(copy);
    std::string s(n > 0 ? std::size_t(n) : 0, '\0');
    if (n > 0) std::vsnprintf(s.data(), s.size() + 1, fmt, args);
    va_end(args);
    return s;
}

// Messages of OpenImageIO may span lines ("PNG read error: ...\nPNG library error"); a
// command's error is one line: the line breaks become "; ".
inline std::string oneLine(std::string text) {
    while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
    for (std::size_t at; (at = text.find('\n')) != std::string::npos;) text.replace(at, 1, "; ");
    return text;
}

}  // namespace oitref
