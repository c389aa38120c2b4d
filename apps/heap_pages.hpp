// The process heap on 2 MB pages (docs/architecture.md, "Start-up"): called first in main.
#pragma once

namespace arfds {

// Grows the main heap in one 64 MiB reservation and asks the kernel to back it with
// transparent huge pages, so that loading a model and flying it take a few page faults
// instead of ~1,300 (each ~8 us on the 2-vCPU VM measured). Memory not touched is not used.
// Linux with glibc only; elsewhere, or when ARFDS_HEAP_PAGES=0, it does nothing.
void use_large_heap_pages();

}  // namespace arfds
