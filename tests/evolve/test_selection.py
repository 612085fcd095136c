"""Parent selection: both methods favour fitter individuals and are deterministic."""

import numpy as np
import pytest

from esp.evolve.selection import elite_indices, select, selection_probabilities


@pytest.mark.parametrize("method", ["rank", "proportional"])
def test_better_individuals_are_picked_more_often(method):
    fitness = [0.1, 0.9, 0.4, 0.0, 0.6]
    picks = select(fitness, method, np.random.default_rng(3), count=20000)
    counts = np.bincount(picks, minlength=5)
    # Order of pick counts follows the order of fitness.
    assert list(np.argsort(-counts, kind="stable")) == [1, 4, 2, 0, 3]


def test_proportional_probabilities_are_fitness_shares():
    p = selection_probabilities([1.0, 3.0, 0.0], "proportional")
    assert p == pytest.approx([0.25, 0.75, 0.0])


def test_proportional_treats_failed_and_non_finite_fitness_as_zero():
    p = selection_probabilities([2.0, -1.0, float("nan"), float("inf")], "proportional")
    assert p == pytest.approx([1.0, 0.0, 0.0, 0.0])


def test_proportional_all_zero_falls_back_to_uniform():
    p = selection_probabilities([0.0, 0.0, 0.0, 0.0], "proportional")
    assert p == pytest.approx([0.25] * 4)
    picks = select([0.0] * 4, "proportional", np.random.default_rng(0), count=4000)
    assert np.bincount(picks, minlength=4).min() > 800


def test_rank_weights_depend_on_order_not_magnitude():
    a = selection_probabilities([0.0, 10.0, 1.0], "rank")
    b = selection_probabilities([0.0, 1.001, 1.0], "rank")
    assert a == pytest.approx(b)
    assert a == pytest.approx(np.array([1, 3, 2]) / 6)


def test_rank_breaks_ties_by_index():
    p = selection_probabilities([0.5, 0.5, 0.5], "rank")
    assert p[0] > p[1] > p[2]


@pytest.mark.parametrize("method", ["rank", "proportional"])
def test_selection_is_deterministic_given_the_rng(method):
    fitness = list(np.random.default_rng(1).random(30))
    a = select(fitness, method, np.random.default_rng(42), count=50)
    b = select(fitness, method, np.random.default_rng(42), count=50)
    c = select(fitness, method, np.random.default_rng(43), count=50)
    assert a == b
    assert a != c


def test_elites_are_the_best_first_with_ties_to_lower_index():
    assert elite_indices([0.2, 0.9, 0.9, float("nan"), 0.5], 3) == [1, 2, 4]


def test_unknown_method_is_refused():
    with pytest.raises(ValueError):
        selection_probabilities([1.0], "tournament")


def test_only_the_surviving_fraction_can_become_parents():
    fitness = [0.1, 0.9, 0.5, 0.3, 0.7, 0.2, 0.0, 0.4]
    for method in ("rank", "proportional"):
        p = selection_probabilities(fitness, method, survivors=0.25)
        assert set(np.flatnonzero(p)) == {1, 4}
        assert p.sum() == pytest.approx(1.0)


def test_survivors_with_no_fitness_at_all_still_choose_among_the_best_ranked():
    p = selection_probabilities([0.0] * 8, "proportional", survivors=0.5)
    assert np.count_nonzero(p) == 4
