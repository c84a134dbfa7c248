// The machine's physical memory as the kernel reports it (/proc/meminfo), to stop meshing with a
// message before the OOM killer ends the process.
#ifndef afm_SystemMemory_h
#define afm_SystemMemory_h

namespace afm
{
double totalMemoryBytes();     // MemTotal; -1 if unknown
double availableMemoryBytes(); // MemAvailable; -1 if unknown
}

#endif
