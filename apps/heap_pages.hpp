// The process heap on 2 MB pages (docs/architecture.md, "Start-up"): called first in main.
#pragma once

namespace arfds {

// Grows the main heap in one 64 MiB reservation and asks the kernel to back it with
// transparent huge pages, so that loading a model and flying it fault memory in 2 MB at a
// time, not 4 KB (a `--no-plot` nominal: about 370 page faults instead of 1,670, each about
// 8 us on the 2-vCPU VM measured; docs/verification.md). Memory not touched is not used.
// Linux with glibc only; elsewhere, or when ARFDS_HEAP_PAGES=0, it does nothing.
void use_large_heap_pages();

}  // namespace arfds
