"""Dynamixel Protocol 1.0 as the AX-12A speaks it: packets, checksums, the control table (pure).

Instruction packet: FF FF id length instruction params... checksum
Status packet:      FF FF id length error params... checksum
length = number of params + 2; checksum = ~(id + length + instruction|error + params) & 0xFF.
"""
from __future__ import annotations

import math

HEADER = b"\xff\xff"
BROADCAST_ID = 0xFE
PING, READ, WRITE, SYNC_WRITE = 0x01, 0x02, 0x03, 0x83

# AX-12A control table (addresses; two-byte values are little-endian)
MODEL_NUMBER, CW_ANGLE_LIMIT, CCW_ANGLE_LIMIT = 0, 6, 8  # EEPROM: kept through power cycles
TEMPERATURE_LIMIT, ALARM_SHUTDOWN = 11, 18  # EEPROM: [deg C] Overheating above it; error bits that cut torque
TORQUE_ENABLE, GOAL_POSITION, MOVING_SPEED = 24, 30, 32  # RAM: reset at power-up
PRESENT_POSITION, PRESENT_SPEED, PRESENT_LOAD, PRESENT_VOLTAGE, PRESENT_TEMPERATURE = 36, 38, 40, 42, 43
LOCK = 47  # 1: the EEPROM area cannot be written until a power cycle
AX12A_MODEL = 12
RPM_PER_SPEED_UNIT = 0.111  # Moving Speed in joint mode: ~0.111 rpm per unit, 1..1023; 0 = no speed control

TICKS = 1024  # goal positions 0..1023 over 300 degrees
CENTRE_TICK = 512
RAD_PER_TICK = math.radians(300.0) / (TICKS - 1)

ERROR_BITS = {0x01: "input voltage", 0x02: "angle limit", 0x04: "overheating", 0x08: "range",
              0x10: "checksum", 0x20: "overload", 0x40: "instruction"}


def moving_speed(rad_per_s: float) -> int:
    """The Moving Speed value for a joint speed [rad/s]: rounded up (the servo is never slower than the
    speed asked for, so it keeps up with goals that move at it), 1..1023."""
    return max(1, min(1023, math.ceil(rad_per_s * 60.0 / (2.0 * math.pi) / RPM_PER_SPEED_UNIT - 1e-9)))


def speed_of(units: int) -> float:
    """[rad/s] of a Moving Speed value (0: no speed control, inf here)."""
    return units * RPM_PER_SPEED_UNIT * 2.0 * math.pi / 60.0 if units else math.inf


def checksum(body: bytes) -> int:
    return (~sum(body)) & 0xFF


def packet(servo_id: int, code: int, params: bytes = b"") -> bytes:
    """An instruction (code = instruction) or status (code = error byte) packet."""
    body = bytes([servo_id, len(params) + 2, code]) + bytes(params)
    return HEADER + body + bytes([checksum(body)])


def sync_write(address: int, values: dict[int, int], size: int = 2) -> bytes:
    """One SYNC_WRITE of `size`-byte `values` {servo id: value} starting at `address`."""
    params = bytes([address, size])
    for servo_id, value in sorted(values.items()):
        params += bytes([servo_id]) + int(value).to_bytes(size, "little")
    return packet(BROADCAST_ID, SYNC_WRITE, params)


def split_packets(buffer: bytearray) -> list[tuple[int, int, bytes, bool]]:
    """Take every complete packet off the front of `buffer`: (id, code, params, checksum_ok)."""
    out = []
    while True:
        start = buffer.find(HEADER)
        if start < 0:
            del buffer[:max(0, len(buffer) - 1)]
            return out
        del buffer[:start]
        if len(buffer) < 4:
            return out
        length = buffer[3]
        if len(buffer) < 4 + length:
            return out
        body, check = bytes(buffer[2:3 + length]), buffer[3 + length]
        del buffer[:4 + length]
        out.append((body[0], body[2], body[3:], checksum(body) == check))


def error_bits(names) -> int:
    """The error byte of the named errors ("overheating", "overload", ...), as Alarm Shutdown takes them."""
    by_name = {name: bit for bit, name in ERROR_BITS.items()}
    return sum(by_name[n] for n in set(names))


def describe_errors(error: int) -> str:
    return ", ".join(name for bit, name in ERROR_BITS.items() if error & bit)
