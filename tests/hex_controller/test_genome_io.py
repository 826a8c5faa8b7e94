import numpy as np
import pytest
import yaml

from hex_controller.gait import GENE_NAMES, GenomeError
from hex_controller.genome_io import dump_gait, genome_from_mapping, load_gait


def test_shipped_gaits_load():
    for name in ("flat_tripod", "all_terrain"):
        genome, config = load_gait(name)
        assert genome.shape == (24,) and config.frequency > 0


def test_dump_and_load_round_trip_with_named_genes(tmp_path):
    genome, config = load_gait("all_terrain")
    path = tmp_path / "g.yaml"
    path.write_text(dump_gait(genome, config, {"name": "copy"}))
    data = yaml.safe_load(path.read_text())
    assert list(data["genes"]) == list(GENE_NAMES)
    again, config2 = load_gait(path)
    assert np.array_equal(again, genome) and config2 == config


def test_a_flat_list_alone_is_accepted_and_named_genes_alone_too():
    genome, _ = load_gait("flat_tripod")
    assert np.array_equal(genome_from_mapping({"genome": genome.tolist()}), genome)
    assert np.array_equal(genome_from_mapping({"genes": dict(zip(GENE_NAMES, genome.tolist()))}), genome)


def test_bad_genome_files_say_what_is_wrong(tmp_path):
    genome, _ = load_gait("flat_tripod")
    genes = dict(zip(GENE_NAMES, genome.tolist()))
    with pytest.raises(GenomeError, match=r"missing gene\(s\) \['rear_tibia_shift'\]"):
        genome_from_mapping({"genes": {k: v for k, v in genes.items() if k != "rear_tibia_shift"}})
    with pytest.raises(GenomeError, match=r"unknown gene\(s\) \['front_knee_range'\]"):
        genome_from_mapping({"genes": {**genes, "front_knee_range": 0.1}})
    edited = {**genes, "front_femur_range": 0.2}
    with pytest.raises(GenomeError, match=r"disagree on \['front_femur_range'\]"):
        genome_from_mapping({"genes": edited, "genome": genome.tolist()})
    with pytest.raises(GenomeError, match="cannot read genome file .*shipped gaits: all_terrain, flat_tripod"):
        load_gait(tmp_path / "missing.yaml")
    with pytest.raises(GenomeError, match="unknown gait field"):
        (tmp_path / "g.yaml").write_text(yaml.safe_dump({"genome": genome.tolist(), "gait": {"speed": 2}}))
        load_gait(tmp_path / "g.yaml")
