// Standard error silenced while an image is read: libpng writes its own line to stderr on a
// damaged file before OpenImageIO reports the error, and a command's error is one line. The
// message is not lost: OpenImageIO keeps it for geterror().
#pragma once

#include <fcntl.h>
#include <unistd.h>

namespace oitref {

// Redirects stderr to /dev/null for its lifetime.
class QuietStderr {
public:
    QuietStderr() : saved_(::dup(STDERR_FILENO)) {
        const int null = ::open("/dev/null", O_WRONLY);
        if (saved_ >= 0 && null >= 0) ::dup2(null, STDERR_FILENO);
        if (null >= 0) ::close(null);
    }
    ~QuietStderr() {
        if (saved_ < 0) return;
        ::dup2(saved_, STDERR_FILENO);
        ::close(saved_);
    }
    QuietStderr(const QuietStderr&) = delete;
    QuietStderr& operator=(const QuietStderr&) = delete;

private:
    int saved_;
};

}  // namespace oitref
