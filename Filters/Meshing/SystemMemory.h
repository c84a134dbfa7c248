// The machine's physical memory as the kernel reports it (/proc/meminfo), to stop meshing with a
// message before the OOM killer ends the process.
//
// Read by hand rather than with vtksys::SystemInformation: its GetAvailablePhysicalMemory() (VTK
// 9.2, ParaView 5.11) is MemFree + Buffers + Cached in MiB, not the kernel's MemAvailable: it
// counts as free the shared-memory/tmpfs pages inside Cached and the kernel's low-watermark
// reserve, which cannot be handed to the mesher, so the watchdog would stop too late (by
// gigabytes on a machine with a full tmpfs); GetHostMemoryAvailable() is the total (or a limit
// from an environment variable).
// Measured here: vtksys 23443 MiB "available" while MemAvailable was 23422 MiB and
// MemFree + Buffers + Cached 23443 MiB. Only the total (GetHostMemoryTotal, KiB) agrees, and
// taking it alone from vtksys would keep this parser anyway.
#ifndef afm_SystemMemory_h
#define afm_SystemMemory_h

namespace afm
{
double totalMemoryBytes();     // MemTotal; -1 if unknown
double availableMemoryBytes(); // MemAvailable; -1 if unknown
// Below this much free memory meshing stops with a message rather than risk the OOM killer:
// AFM_MEMORY_RESERVE_MB, or by default 3% of `total` and at least 256 MB.
double reservedMemoryBytes(double total);
}

#endif
