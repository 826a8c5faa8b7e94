"""Eighteen emulated AX-12As on a pseudo-terminal: the bus the driver is tested against.

The driver opens the pty's slave end like a USB2Dynamixel; a thread here reads the master
end, answers Protocol 1.0 PING, READ, WRITE (to one id or broadcast) and SYNC_WRITE as AX-12As would (status
packets with checksums, status return level 2), and moves each servo's present position
towards its goal at its Moving Speed (the no-load speed at most) while its torque is on. A goal
outside the servo's CW/CCW Angle Limits sets its Angle Limit error bit until a goal inside them
arrives, and is not taken (the manual says only that the bit is set: keeping the last goal is
the cautious reading); a locked EEPROM (Lock = 1) ignores writes to the EEPROM area. Faults can
be injected: an error bit a servo reports, or a servo that stops answering.
"""
from __future__ import annotations

import os
import select
import threading
import time
import tty

from .protocol import (ALARM_SHUTDOWN, AX12A_MODEL, BROADCAST_ID, CCW_ANGLE_LIMIT, CENTRE_TICK, CW_ANGLE_LIMIT,
                       GOAL_POSITION, LOCK, MODEL_NUMBER, MOVING_SPEED, PING, PRESENT_POSITION, PRESENT_TEMPERATURE,
                       PRESENT_VOLTAGE, RAD_PER_TICK, READ, SYNC_WRITE, TEMPERATURE_LIMIT, TICKS, TORQUE_ENABLE, WRITE,
                       packet, speed_of, split_packets)

EEPROM_END = 24  # addresses below this are the EEPROM area
ANGLE_LIMIT_ERROR = 0x02

NO_LOAD_SPEED = 6.18  # [rad/s] AX-12A at 12 V


class EmulatedServo:
    def __init__(self, servo_id: int):
        self.table = bytearray(50)
        self.table[MODEL_NUMBER:MODEL_NUMBER + 2] = AX12A_MODEL.to_bytes(2, "little")
        self.table[3] = servo_id
        self.table[PRESENT_VOLTAGE], self.table[PRESENT_TEMPERATURE] = 120, 35
        self.set(CW_ANGLE_LIMIT, 0)  # the factory's limits: the whole 300 deg, 70 C, shutdown on overheating and
        self.set(CCW_ANGLE_LIMIT, TICKS - 1)  # overload
        self.table[TEMPERATURE_LIMIT], self.table[ALARM_SHUTDOWN] = 70, 0x24
        self.position = float(CENTRE_TICK)
        self.set(GOAL_POSITION, CENTRE_TICK)
        self.error = 0  # injected error bits
        self.limit_error = 0  # ANGLE_LIMIT_ERROR while the last goal written was outside the angle limits
        self.silent = False
        self.writes = 0  # goal positions received
        self.eeprom_writes = 0  # writes to the EEPROM area (its cells wear out)

    def get(self, address: int, size: int = 2) -> int:
        return int.from_bytes(self.table[address:address + size], "little")

    def set(self, address: int, value: int, size: int = 2) -> None:
        self.table[address:address + size] = int(value).to_bytes(size, "little")

    def advance(self, dt: float) -> None:
        if self.table[TORQUE_ENABLE]:
            speed = min(NO_LOAD_SPEED, speed_of(self.get(MOVING_SPEED)))
            goal, step = self.get(GOAL_POSITION), speed / RAD_PER_TICK * dt
            self.position += max(-step, min(step, goal - self.position))
        self.set(PRESENT_POSITION, round(self.position))


class EmulatedBus:
    """Servos with the given ids behind a pty; `port` is the device path to open."""

    def __init__(self, ids):
        self.servos = {i: EmulatedServo(i) for i in ids}
        self.master, slave = os.openpty()
        tty.setraw(slave)
        self.port = os.ttyname(slave)
        self._slave = slave
        self.received: list[bytes] = []  # every instruction packet, as sent
        self._stop = threading.Event()
        self._last = time.monotonic()
        self._thread = threading.Thread(target=self._serve, daemon=True)
        self._thread.start()

    def close(self) -> None:
        """Stop serving and close the pty (to a driver that has it open: the adapter is gone); twice is fine."""
        if self._stop.is_set():
            return
        self._stop.set()
        self._thread.join(2)
        os.close(self.master)
        os.close(self._slave)

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()

    def _serve(self) -> None:
        buffer = bytearray()
        while not self._stop.is_set():
            ready, _, _ = select.select([self.master], [], [], 0.05)
            if not ready:
                continue
            try:
                buffer += os.read(self.master, 4096)
            except OSError:
                return
            now = time.monotonic()
            for servo in self.servos.values():
                servo.advance(now - self._last)
            self._last = now
            for servo_id, instruction, params, ok in split_packets(buffer):
                self.received.append(packet(servo_id, instruction, params))
                self._execute(servo_id, instruction, params, ok)

    def _reply(self, servo: EmulatedServo, params: bytes = b"", error: int = 0) -> None:
        if not servo.silent:
            os.write(self.master, packet(servo.table[3], servo.error | servo.limit_error | error, params))

    def _execute(self, servo_id: int, instruction: int, params: bytes, ok: bool) -> None:
        if instruction == SYNC_WRITE:
            address, size = params[0], params[1]
            for k in range(2, len(params), size + 1):
                servo = self.servos.get(params[k])
                if servo is not None and ok:
                    self._write(servo, address, params[k + 1:k + 1 + size])
            return
        if servo_id == BROADCAST_ID and instruction == WRITE and ok:  # every servo executes it, none answers
            for servo in self.servos.values():
                self._write(servo, params[0], params[1:])
            return
        servo = self.servos.get(servo_id)
        if servo is None:
            return
        if not ok:
            self._reply(servo, error=0x10)
        elif instruction == PING:
            self._reply(servo)
        elif instruction == READ:
            address, size = params[0], params[1]
            self._reply(servo, bytes(servo.table[address:address + size]))
        elif instruction == WRITE:
            self._write(servo, params[0], params[1:])
            self._reply(servo)
        else:
            self._reply(servo, error=0x40)

    @staticmethod
    def _write(servo: EmulatedServo, address: int, data: bytes) -> None:
        if address < EEPROM_END:
            if servo.table[LOCK]:
                return
            servo.eeprom_writes += 1  # each one wears the cells, changed or not
        if address == GOAL_POSITION and len(data) >= 2:
            goal = min(int.from_bytes(data[:2], "little"), TICKS - 1)
            if not servo.get(CW_ANGLE_LIMIT) <= goal <= servo.get(CCW_ANGLE_LIMIT):
                servo.limit_error = ANGLE_LIMIT_ERROR  # the goal is not taken
                data = servo.table[GOAL_POSITION:GOAL_POSITION + 2] + data[2:]
            else:
                servo.limit_error = 0
                data = goal.to_bytes(2, "little") + data[2:]
            servo.table[address:address + len(data)] = data
            servo.writes += 1  # counted once stored: a test that sees the count sees the goal
            return
        servo.table[address:address + len(data)] = data
