#!/usr/bin/env python3
"""An independent encoder of one MAVLink 2 TIMESYNC (id 111) frame, for
codec_test.cc: nothing here is shared with reckon's codec.

  timesync_frame.py SEQ SYSID COMPID TC1 TS1 TARGET_SYSTEM TARGET_COMPONENT

prints the frame as hex bytes. The layout is the one the MAVLink
specification gives (serialization page; common.xml's TIMESYNC): header
FD len incompat compat seq sysid compid msgid(3, LE); payload tc1 int64 LE,
ts1 int64 LE, then the extensions target_system, target_component (uint8);
trailing zero bytes of the payload stripped (at least one kept); CRC-16/MCRF4XX
over header bytes 1..9 and the payload, then CRC_EXTRA, low byte first.

The CRC here is the bitwise definition (reflected polynomial 0x8408, init
0xFFFF, no final XOR), not the byte-wise shift trick of the C library that
reckon uses. CRC_EXTRA is derived as mavgen does (the CRC of "TIMESYNC " and
"int64_t tc1 int64_t ts1 ", extensions excluded, folded to 8 bits) and
checked against the published value 34."""
import struct
import sys


def crc16_mcrf4xx(data, crc=0xFFFF):
    for byte in data:
        crc ^= byte
        for _ in range(8):
            crc = (crc >> 1) ^ 0x8408 if crc & 1 else crc >> 1
    return crc


assert crc16_mcrf4xx(b"123456789") == 0x6F91, "CRC-16/MCRF4XX check value"

extra_crc = crc16_mcrf4xx(b"TIMESYNC int64_t tc1 int64_t ts1 ")
CRC_EXTRA = (extra_crc & 0xFF) ^ (extra_crc >> 8)
assert CRC_EXTRA == 34, f"TIMESYNC CRC_EXTRA {CRC_EXTRA}, published 34"

seq, sysid, compid, tc1, ts1, tsys, tcomp = (int(a) for a in sys.argv[1:8])
payload = struct.pack("<qqBB", tc1, ts1, tsys, tcomp)
while len(payload) > 1 and payload[-1] == 0:
    payload = payload[:-1]
msgid = 111
header = bytes([0xFD, len(payload), 0, 0, seq, sysid, compid, msgid & 0xFF, (msgid >> 8) & 0xFF, msgid >> 16])
crc = crc16_mcrf4xx(header[1:] + payload)
crc = crc16_mcrf4xx(bytes([CRC_EXTRA]), crc)
frame = header + payload + struct.pack("<H", crc)
print(" ".join(f"{b:02x}" for b in frame))
