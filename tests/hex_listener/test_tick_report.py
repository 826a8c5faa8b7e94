"""sim/tick_report on the wire: exact round trip of every float, and any malformed report refused naming it."""
import numpy as np
import pytest
from hypothesis import given, settings, strategies as st
from rclpy.serialization import deserialize_message, serialize_message

from diagnostic_msgs.msg import DiagnosticArray
from hex_common.contacts import LINK_KINDS, ContactSample, TickReport
from hex_common.messages import TICK_REPORT_STATUS, tick_report_from_msg, tick_report_msg, time_msg
from hex_common.robot_model import JOINT_NAMES

FLOATS = st.floats(allow_nan=False, allow_infinity=False, width=64)


@settings(max_examples=200, deadline=None)
@given(st.lists(FLOATS, min_size=len(LINK_KINDS), max_size=len(LINK_KINDS)), FLOATS, FLOATS,
       st.lists(FLOATS, min_size=len(JOINT_NAMES), max_size=len(JOINT_NAMES)),
       st.text(st.characters(blacklist_characters="\x00", blacklist_categories=("Cs",)), max_size=40),  # C strings
       st.integers(0, 2**40))
def test_a_report_comes_back_from_the_wire_to_the_bit(impulse, thorax, self_time, temps, shutdown, ns):
    report = TickReport(ContactSample(np.array(impulse), thorax, self_time), np.array(temps), shutdown)
    wire = serialize_message(tick_report_msg(report, time_msg(ns)))
    t_ns, back = tick_report_from_msg(deserialize_message(wire, DiagnosticArray))
    assert t_ns == ns and back.shutdown == shutdown
    assert back.contacts.impulse.tobytes() == np.array(impulse).tobytes()  # -0.0 and all: the same bits
    assert (back.contacts.thorax_time, back.contacts.self_contact_time) == (thorax, self_time)
    assert back.servo_temperatures.tobytes() == np.array(temps).tobytes()


def _report():
    return tick_report_msg(TickReport(ContactSample.zero(), np.full(len(JOINT_NAMES), 25.0)), time_msg(10**9))


_KEYS = {"impulse": len(LINK_KINDS), "thorax_time": 1, "self_contact_time": 1, "servo_temperatures": len(JOINT_NAMES)}


def _with(key: str, text: str):
    msg = _report()
    next(v for v in msg.status[0].values if v.key == key).value = text
    return msg


def _parsed(report: TickReport, key: str) -> list[float]:
    c = report.contacts
    return {"impulse": list(c.impulse), "thorax_time": [c.thorax_time], "self_contact_time": [c.self_contact_time],
            "servo_temperatures": list(report.servo_temperatures)}[key]


@settings(max_examples=200, deadline=None)
@given(st.sampled_from(sorted(_KEYS)), st.data(), st.sampled_from([" ", "  ", "\t", " \n "]))
def test_a_value_of_its_numbers_written_any_way_reads_back_as_them(key, data, gap):
    numbers = data.draw(st.lists(FLOATS, min_size=_KEYS[key], max_size=_KEYS[key]))
    _, back = tick_report_from_msg(_with(key, gap.join(map(repr, numbers))))
    assert _parsed(back, key) == numbers


_TOKEN = st.one_of(FLOATS.map(repr), st.sampled_from(["nan", "inf", "-inf", "NaN", "1e999"]),
                   st.text(st.sampled_from(list("xyz,;_()")), min_size=1, max_size=4))


@settings(max_examples=300, deadline=None)
@given(st.sampled_from(sorted(_KEYS)), st.lists(_TOKEN, max_size=25))
def test_a_value_that_is_not_its_count_of_finite_numbers_is_refused_naming_the_report(key, tokens):
    def finite(token):
        return token not in ("nan", "inf", "-inf", "NaN", "1e999") and not set(token) & set("xyz,;_()")
    good = len(tokens) == _KEYS[key] and all(finite(t) for t in tokens)  # rule stated apart from the parser
    msg = _with(key, " ".join(tokens))
    if good:
        assert _parsed(tick_report_from_msg(msg)[1], key) == [float(t) for t in tokens]
    else:
        with pytest.raises(ValueError, match="malformed sim/tick_report message"):
            tick_report_from_msg(msg)


def test_a_report_without_its_status_or_a_value_is_refused():
    msg = _report()
    msg.status[0].name = "other"
    with pytest.raises(ValueError, match=f"no {TICK_REPORT_STATUS} status"):
        tick_report_from_msg(msg)
    msg = _report()
    msg.status[0].values = [v for v in msg.status[0].values if v.key != "thorax_time"]
    with pytest.raises(ValueError, match="malformed sim/tick_report message: 'thorax_time'"):
        tick_report_from_msg(msg)
