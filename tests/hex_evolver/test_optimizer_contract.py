"""The Optimizer seam's contract (docs/seams/optimizer.md): every optimizer in OPTIMIZERS passes it."""
import json

import numpy as np
import pytest

from hex_controller.gait import GENE_HIGH, GENE_LOW, validate_genome
from hex_controller.genome_io import load_gait
from hex_evolver.evolution.optimizer import OPTIMIZERS, Optimizer, make_optimizer, restore_optimizer
from hex_evolver.evolution.paper_ea import EAConfig

CONFIG = EAConfig(population=8, generations=3, seed=11)
SEED = load_gait("all_terrain")[0]


def fitness(genome) -> float:  # a smooth landscape with its top inside the domain
    return -float(np.sum(((np.asarray(genome) - (GENE_LOW + GENE_HIGH) / 2) / (GENE_HIGH - GENE_LOW)) ** 2))


def results(genomes) -> list[dict]:
    """Trial results as a run tells them (TrialResult.as_dict), their behaviour a function of the genome."""
    return [{"fitness": fitness(g), "heading": float(g[1] - np.pi) / 2, "elapsed": 10.0,
             "body_contact_time": 10.0 * float(g[2] / GENE_HIGH[2])} for g in genomes]


def tell(opt, genomes) -> None:
    opt.tell([fitness(g) for g in genomes], results(genomes))


@pytest.fixture(params=sorted(OPTIMIZERS))
def name(request):
    return request.param


def test_it_asks_valid_genomes_and_finishes_after_its_budget(name):
    opt = make_optimizer(name, CONFIG, SEED)
    assert isinstance(opt, Optimizer) and opt.name == name and opt.generation == 0
    told = 0
    while not opt.done:
        genomes = opt.ask()
        assert len(genomes) == CONFIG.population
        for g in genomes:
            np.testing.assert_array_equal(validate_genome(g), g)  # in the genes' domain
        tell(opt, genomes)
        told += 1
        assert opt.generation == told
    assert told == CONFIG.generations
    with pytest.raises(RuntimeError, match=f"the run is complete after {CONFIG.generations} generations"):
        opt.ask()


def test_bad_tells_are_refused_and_change_nothing(name):
    opt = make_optimizer(name, CONFIG, SEED)
    with pytest.raises(RuntimeError, match="before ask"):
        opt.tell([0.0] * CONFIG.population)
    genomes = opt.ask()
    before = json.dumps(opt.state())
    for bad in ([0.0] * (CONFIG.population - 1), [0.0] * (CONFIG.population - 1) + [float("nan")]):
        with pytest.raises(ValueError, match=rf"tell\(\) needs {CONFIG.population} finite fitnesses, in ask\(\) order"):
            opt.tell(bad, results(genomes)[:len(bad)])
    assert json.dumps(opt.state()) == before
    tell(opt, genomes)


def test_a_restored_checkpoint_continues_exactly(name):
    straight = make_optimizer(name, CONFIG, SEED)
    resumed = make_optimizer(name, CONFIG, SEED)
    tell(straight, straight.ask())
    tell(resumed, resumed.ask())
    resumed = restore_optimizer(json.loads(json.dumps(resumed.state())))  # through JSON, as on disk
    assert resumed.name == name
    while not straight.done:
        a, b = straight.ask(), resumed.ask()
        np.testing.assert_array_equal(np.array(a), np.array(b))
        tell(straight, a)
        tell(resumed, b)
    assert resumed.done


def test_the_same_seed_gives_the_same_run_and_another_seed_another(name):
    def first_generation(seed):
        return np.array(make_optimizer(name, EAConfig(population=8, generations=3, seed=seed), SEED).ask())

    np.testing.assert_array_equal(first_generation(4), first_generation(4))
    assert not np.array_equal(first_generation(4), first_generation(5))


def test_an_unknown_optimizer_is_refused_with_the_list():
    with pytest.raises(ValueError, match="unknown optimizer 'cma'; optimizers: paper"):
        make_optimizer("cma", CONFIG, SEED)
    with pytest.raises(ValueError, match="unknown optimizer"):
        restore_optimizer({"optimizer": "cma"})


def test_a_checkpoint_from_before_the_seam_is_the_papers_ea():
    state = make_optimizer("paper", CONFIG, SEED).state()
    del state["optimizer"]
    assert restore_optimizer(state).name == "paper"


def test_it_climbs_a_smooth_landscape_and_does_not_touch_numpys_global_stream(name):
    np.random.seed(123)
    before = np.random.get_state()[1].copy()
    opt = make_optimizer(name, EAConfig(population=12, generations=12, seed=2), SEED)
    means, bests = [], []
    while not opt.done:
        genomes = opt.ask()
        scores = [fitness(g) for g in genomes]
        means.append(np.mean(scores))
        bests.append(max(scores))
        opt.tell(scores, results(genomes))
    assert max(bests) > bests[0] + 0.05 * abs(bests[0])  # it finds better genomes than it started with (6-40 %)
    if name != "map-elites":  # quality diversity spends its budget on covering behaviours, not on the mean
        assert means[-1] > means[0] + 0.2 * abs(means[0])  # the mean moves up the hill (by 22-38 % with seeds 0-3)
    np.testing.assert_array_equal(np.random.get_state()[1], before)


def test_it_searches_the_extended_genes_too(name):
    from hex_evolver.evolution.genes import GENE_SPACES

    space = GENE_SPACES["extended"]
    seed = space.join(SEED, load_gait("all_terrain")[1])
    opt = make_optimizer(name, EAConfig(population=8, generations=2, seed=3, genes="extended"), seed)
    asked = []
    while not opt.done:
        genomes = opt.ask()
        for g in genomes:
            np.testing.assert_array_equal(space.validate(g), g)  # 26 genes, each in its domain
        asked += genomes
        opt.tell([fitness(g[:24]) for g in genomes], results([g[:24] for g in genomes]))
    extra = np.array([g[24:] for g in asked])
    assert len({tuple(e) for e in extra}) > 1  # the gait genes are searched, not held at the seed's
    restored = restore_optimizer(json.loads(json.dumps(opt.state())))
    assert restored.space.name == "extended"
