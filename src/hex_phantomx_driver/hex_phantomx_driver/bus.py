"""The servo bus through dynamixel-sdk (Protocol 1.0): open, ping, sync-write goals, read, torque."""
from __future__ import annotations

import functools
import termios

from dynamixel_sdk import COMM_SUCCESS, GroupSyncWrite, PacketHandler, PortHandler

from .protocol import ALARM_SHUTDOWN, BROADCAST_ID, CW_ANGLE_LIMIT, GOAL_POSITION, MOVING_SPEED, PRESENT_LOAD, \
    PRESENT_POSITION, PRESENT_TEMPERATURE, PRESENT_VOLTAGE, TEMPERATURE_LIMIT, TORQUE_ENABLE, describe_errors


PING_ATTEMPTS = 3  # tries of a ping, a read or a torque write before a servo counts as not answering


class BusError(RuntimeError):
    """The port or a servo failed; the message names the port or the servo id."""


class PortLost(BusError):
    """The serial port itself failed (unplugged adapter, lost power): no servo can be reached through it."""


_PORT_FAILURES = (OSError, termios.error)  # pyserial's SerialException is an OSError; a flush of a gone tty is not


def _port_lost(method):
    """The bus call, with a failing serial port (unplugged adapter, lost power) as a PortLost that names
    the port, like every other bus fault. Whatever interrupts a call (a failure, a Ctrl-C mid-packet) releases
    the SDK's busy flag it leaves set, which would refuse every later call: the shutdown's park and torque off."""
    @functools.wraps(method)
    def call(self, *args, **kwargs):
        try:
            return method(self, *args, **kwargs)
        except _PORT_FAILURES as err:
            self.port.is_using = False
            raise PortLost(f"serial port {self.port.getPortName()} failed: {err} (unplugged or unpowered?)") from err
        except BaseException:
            self.port.is_using = False
            raise
    return call


LATENCY_TIMER = 16  # [ms] the USB serial adapter's latency timer (FTDI's default; a U2D2 may be set to 1)


class _Port(PortHandler):
    """The SDK's port with the adapter's latency timer as a setting (the SDK fixes it at 16 ms for every port):
    a status packet is waited for 2 latency timers and 2 ms beyond its bytes' time on the wire."""

    def __init__(self, name: str, latency_ms: float):
        super().__init__(name)
        self.latency_ms = latency_ms

    def setPacketTimeout(self, packet_length):  # noqa: N802 (the SDK's name)
        self.packet_start_time = self.getCurrentTime()
        self.packet_timeout = self.tx_time_per_byte * packet_length + self.latency_ms * 2.0 + 2.0


class ServoBus:
    def __init__(self, port: str, baudrate: int = 1_000_000, names: dict | None = None,
                 latency_ms: float = LATENCY_TIMER):
        self.names = names or {}  # servo id -> joint name, for messages
        self.port = _Port(port, latency_ms)
        self.packets = PacketHandler(1.0)
        try:
            opened = self.port.openPort() and self.port.setBaudRate(baudrate)
        except Exception as err:  # pyserial raises SerialException (an OSError) for a missing port
            raise BusError(f"cannot open serial port {port}: {err}") from err
        if not opened:
            raise BusError(f"cannot open serial port {port} at {baudrate} baud")
        self._goals = GroupSyncWrite(self.port, self.packets, GOAL_POSITION, 2)

    @_port_lost
    def reopen(self) -> None:
        """Open the port again (after a PortLost: the adapter plugged back in under the same name; a udev
        symlink such as /dev/serial/by-id/... keeps it); PortLost while it is still gone."""
        self.close()
        self.port.is_using = False
        if not self.port.openPort():
            raise PortLost(f"cannot open serial port {self.port.getPortName()} again")

    def close(self) -> None:
        if self.port.is_open:
            try:
                self.port.closePort()
            except _PORT_FAILURES:  # the device is already gone: nothing left to close
                pass

    def _who(self, servo_id: int) -> str:
        return f"servo id {servo_id}" + (f" ({self.names[servo_id]})" if servo_id in self.names else "")

    @_port_lost
    def ping_all(self, ids, attempts: int = PING_ATTEMPTS) -> None:
        """Every servo answers a ping (each asked up to `attempts` times: a single lost status packet, or a reply
        later than the SDK's packet timeout, is not a missing servo)."""
        missing = [i for i in ids
                   if not any(self.packets.ping(self.port, i)[1] == COMM_SUCCESS for _ in range(attempts))]
        if missing:
            raise BusError(f"{', '.join(self._who(i) for i in missing)} did not answer a ping on "
                           f"{self.port.getPortName()}: check power, cabling and ids")

    @_port_lost
    def write_goals(self, ticks: dict[int, int]) -> None:
        """All goals in one SYNC_WRITE: every servo gets its goal in the same packet, or none does."""
        if any(not 0 <= t <= 1023 for t in ticks.values()):
            raise ValueError(f"goal ticks out of 0..1023: {ticks}")
        self._goals.clearParam()
        for servo_id, t in ticks.items():
            self._goals.addParam(servo_id, [t & 0xFF, t >> 8])
        result = self._goals.txPacket()
        self._goals.clearParam()
        if result != COMM_SUCCESS:
            raise BusError(f"sync write failed: {self.packets.getTxRxResult(result)}")

    @_port_lost
    def read_state(self, servo_id: int) -> tuple[int, int, int, int, int, bool]:
        """(position ticks, load, voltage [0.1 V], temperature [C], error bits, torque enabled) of one servo,
        in one READ from Torque Enable to Present Temperature."""
        data, error = self._read(servo_id, TORQUE_ENABLE, PRESENT_TEMPERATURE - TORQUE_ENABLE + 1)
        at = lambda address: data[address - TORQUE_ENABLE]  # noqa: E731
        position = at(PRESENT_POSITION) | at(PRESENT_POSITION + 1) << 8
        load = at(PRESENT_LOAD) | at(PRESENT_LOAD + 1) << 8
        return position, load, at(PRESENT_VOLTAGE), at(PRESENT_TEMPERATURE), error, bool(at(TORQUE_ENABLE))

    def _read(self, servo_id: int, address: int, length: int) -> tuple[bytes, int]:
        """(`length` bytes from `address`, the servo's error bits): a lost or late status packet is tried
        again, not taken for a silent servo."""
        for _ in range(PING_ATTEMPTS):
            data, result, error = self.packets.readTxRx(self.port, servo_id, address, length)
            if result == COMM_SUCCESS:
                return bytes(data), error
        raise BusError(f"{self._who(servo_id)} did not answer: {self.packets.getTxRxResult(result)}")

    def _write(self, servo_id: int, address: int, data: bytes) -> tuple[int, int]:
        """(the SDK's result, the servo's error bits) of writing `data` at `address`, tried again after a lost or
        late status packet (writing the same value twice is harmless)."""
        for _ in range(PING_ATTEMPTS):
            result, error = self.packets.writeTxRx(self.port, servo_id, address, len(data), list(data))
            if result == COMM_SUCCESS:
                break
        return result, error

    def _write_checked(self, servo_id: int, address: int, data: bytes, what: str) -> None:
        """Write `data` at `address`, then read it back: BusError naming `what` if the servo did not keep it."""
        self._write(servo_id, address, data)
        if self._read(servo_id, address, len(data))[0] != data:
            raise BusError(f"{self._who(servo_id)} did not keep its {what}")

    @_port_lost
    def configure(self, servo_id: int, cw: int, ccw: int, speed: int, temperature_limit: int = 70,
                  shutdown: int = 0x24) -> bool:
        """The servo's own limits: CW/CCW Angle Limits `cw`..`ccw` [ticks] (a goal outside them is refused by the
        servo itself), its Temperature Limit [deg C] and the error bits its Alarm Shutdown cuts torque on (the
        sim's servo model assumes the factory's 70 C and 0x24, overheating and overload) in EEPROM, written only
        where they differ (its cells wear out); Moving Speed `speed` in RAM (lost at a power cycle or brown-out:
        written every time). Each read back. True if the EEPROM was written."""
        if not 0 <= cw < ccw <= 1023:  # (both 0 would be wheel mode: endless turning)
            raise ValueError(f"angle limits must be 0 <= cw < ccw <= 1023 ticks, got {cw}, {ccw}")
        eeprom, _ = self._read(servo_id, CW_ANGLE_LIMIT, ALARM_SHUTDOWN - CW_ANGLE_LIMIT + 1)
        wanted = [(CW_ANGLE_LIMIT, cw.to_bytes(2, "little") + ccw.to_bytes(2, "little"), "angle limits"),
                  (TEMPERATURE_LIMIT, bytes([temperature_limit]), "temperature limit"),
                  (ALARM_SHUTDOWN, bytes([shutdown]), "alarm shutdown")]
        written = False
        for address, data, what in wanted:
            at = address - CW_ANGLE_LIMIT
            if eeprom[at:at + len(data)] != data:
                self._write_checked(servo_id, address, data, f"{what} (is its EEPROM locked? Lock is cleared by a "
                                                             f"power cycle)")
                written = True
        self._write_checked(servo_id, MOVING_SPEED, speed.to_bytes(2, "little"), "moving speed")
        return written

    @_port_lost
    def set_torque(self, ids, on: bool) -> None:
        """Torque on for every servo (BusError at the first that does not take it or reports an error), or off
        (`torque_off`)."""
        if not on:
            return self.torque_off(ids)
        for servo_id in ids:
            result, error = self._write(servo_id, TORQUE_ENABLE, b"\x01")
            if result != COMM_SUCCESS:
                raise BusError(f"{self._who(servo_id)} did not take torque on: "
                               f"{self.packets.getTxRxResult(result)}")
            if error:
                raise BusError(f"{self._who(servo_id)} reports {describe_errors(error)}")

    @_port_lost
    def torque_off(self, ids) -> None:
        """Every servo's torque off, whatever any of them reports: one broadcast WRITE (which no servo answers and
        none can refuse), then each servo's Torque Enable read back and written again if still set. A servo's
        alarm bits do not stop this. BusError, after trying them all, naming those still on or not answering."""
        self.packets.write1ByteTxOnly(self.port, BROADCAST_ID, TORQUE_ENABLE, 0)
        failed = []
        for servo_id in ids:
            for _ in range(PING_ATTEMPTS):
                value, result, _ = self.packets.read1ByteTxRx(self.port, servo_id, TORQUE_ENABLE)
                if result == COMM_SUCCESS and value == 0:
                    break
                self.packets.write1ByteTxRx(self.port, servo_id, TORQUE_ENABLE, 0)
            else:
                failed.append(self._who(servo_id))
        if failed:
            raise BusError(f"{', '.join(failed)} did not confirm torque off: cut the servo power")
