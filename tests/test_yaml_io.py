"""The project's YAML: numbers as YAML 1.2 reads them, and what it writes reads back as it was."""
import math

from hypothesis import given, settings, strategies as st

from hex_common.yaml_io import safe_dump, safe_load

SCALARS = st.one_of(st.text(max_size=12), st.text(st.sampled_from(list("0123456789.eE+-_:")), max_size=8),
                    st.floats(allow_nan=False), st.integers(-10**6, 10**6), st.booleans(), st.none())


@settings(max_examples=400, deadline=None)
@given(st.dictionaries(st.text(st.characters(codec="ascii", categories=("L", "N")), min_size=1, max_size=8),
                       SCALARS | st.lists(SCALARS, max_size=4), max_size=5))
def test_what_is_written_reads_back_as_it_was(data):
    """A genome file's name or course written as '1e5' used to come back as the number 100000.0."""
    back = safe_load(safe_dump(data))
    assert back == data and all(type(back[k]) is type(v) for k, v in data.items())


def test_numbers_in_exponent_form_are_numbers_and_other_text_stays_text():
    assert safe_load("[5e-2, 1e308, .5e3, -1.e3, 1e, e5, 1.2.3, 0.5, 7, .inf, -.inf]")[:10] == [
        0.05, 1e308, 500.0, -1000.0, "1e", "e5", "1.2.3", 0.5, 7, math.inf]


def test_a_date_is_text_as_in_yaml_1_2_so_a_course_may_be_named_by_one():
    from hex_sim.course import course_text, parse_course_text

    assert safe_load("name: 2024-05-01") == {"name": "2024-05-01"}
    text = course_text("flat")
    assert "name: flat" in text
    assert parse_course_text(text.replace("name: flat", "name: 2024-05-01"), source="dated").name == "2024-05-01"
