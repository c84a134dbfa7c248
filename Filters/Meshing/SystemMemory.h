// The machine's physical memory as the kernel reports it (/proc/meminfo), to stop meshing with a
// message before the OOM killer ends the process.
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
