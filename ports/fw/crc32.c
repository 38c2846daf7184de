/* CRC-32 (IEEE 802.3 polynomial 0xEDB88320, reflected, init and final xor
 * 0xFFFFFFFF: the zlib/PNG CRC) with a 16-entry nibble table: 64 bytes of
 * flash instead of the 1 KiB byte table, two lookups per byte.  The frame
 * CRC is not on the measured path (the band sink closes the counted region),
 * so its speed does not enter the instruction figures. */
#include "fw.h"

static const uint32_t crc_nibble[16] = {
    0x00000000u, 0x1DB71064u, 0x3B6E20C8u, 0x26D930ACu,
    0x76DC4190u, 0x6B6B51F4u, 0x4DB26158u, 0x5005713Cu,
    0xEDB88320u, 0xF00F9344u, 0xD6D6A3E8u, 0xCB61B38Cu,
    0x9B64C2B0u, 0x86D3D2D4u, 0xA00AE278u, 0xBDBDF21Cu
};

uint32_t fxr_fw_crc32(uint32_t crc, const uint8_t *p, uint32_t n)
{
    crc = ~crc;
    while (n--) {
        crc ^= *p++;
        crc = (crc >> 4) ^ crc_nibble[crc & 15u];
        crc = (crc >> 4) ^ crc_nibble[crc & 15u];
    }
    return ~crc;
}
