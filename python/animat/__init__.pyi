# Types of the animat module (python/bind_*.cc); tests/test_animat.py checks that every public
# name of the module is here, with the parameters of its text signature.
from os import PathLike
from typing import Iterable, Sequence

import numpy as np
import numpy.typing as npt

__version__: str
BUILT_FOR: str
ELEMENT_DTYPE: np.dtype
ELEMENT_TYPES: str

class InputError(ValueError): ...

class Experiment:
    name: str
    task: str
    backend: str
    controller: str
    seed: int
    generations: int
    population: int
    source: str
    def keys(self) -> list[str]: ...
    def __getitem__(self, key: str) -> float | int | bool | str | list[float] | list[int]: ...
    def __contains__(self, key: str) -> bool: ...
    def with_set(self, set: Sequence[str]) -> Experiment: ...
    def to_yaml(self) -> str: ...

class Genome:
    source: str
    def __init__(self, elements: npt.ArrayLike, source: str = "<elements>") -> None: ...
    def __len__(self) -> int: ...
    @property
    def elements(self) -> np.ndarray: ...
    @property
    def origin(self) -> dict[str, str]: ...
    @property
    def recorded_fitness(self) -> float | None: ...
    @property
    def evaluation_seed(self) -> int | None: ...
    def to_yaml(self) -> str: ...

class Evaluation:
    viable: bool
    reason: str
    fitness: float
    displacement: float
    @property
    def remaining(self) -> np.ndarray: ...
    @property
    def food_steps(self) -> np.ndarray: ...
    cells: int
    chambers: int
    line: bool
    simulated_steps: int

class AssaySide:
    placements: int
    reach_signal: float
    reach_blind: float
    final_signal: float
    final_blind: float
    closed_signal: float
    closed_blind: float
    path_signal: float
    path_blind: float
    turn_signal: float
    turn_blind: float
    travel_reached: float

class BodyShape:
    cells: int
    chambers: int
    along: float
    across: float
    kind: str

class Assay:
    evaluation: Evaluation
    verdict: str
    swims: bool
    chemotactic: bool
    body_length: float
    shape: BodyShape
    left: AssaySide
    right: AssaySide
    forage_signal: int
    forage_blind: int
    behaviour: str
    csv: str
    report: str

class RobustnessLevel:
    value: str
    size: float
    reach_signal: np.ndarray
    reach_blind: np.ndarray
    turn_signal: np.ndarray
    chemotactic: int
    swims: int
    not_viable: int

class Robustness:
    key: str
    first_seed: int
    draws: int
    levels: list[RobustnessLevel]
    table: str
    csv: str
    def svg(self, title: str = "") -> str: ...

class ReplayPhase:
    name: str
    summary: str
    food: tuple[float, float] | None
    frames: int
    step: np.ndarray
    cells: np.ndarray
    positions: np.ndarray
    activation: np.ndarray
    centre_of_mass: np.ndarray
    topology: np.ndarray
    topologies: list[dict]

class Replay:
    title: str
    evaluation: Evaluation
    experiment: str
    backend: str
    controller: str
    stride: int
    cell_radius: float
    food_radius: float
    signal_range: float
    channels: list[str]
    channel_max: list[float]
    phases: list[ReplayPhase]
    def phase(self, name: str) -> ReplayPhase: ...
    def state(self, phase: str) -> np.ndarray: ...

def load_experiment(path: str | PathLike, set: Sequence[str] = []) -> Experiment: ...
def default_experiment(set: Sequence[str] = []) -> Experiment: ...
def parse_experiment(
    text: str, source: str = "<string>", base_dir: str | PathLike = ".", set: Sequence[str] = []
) -> Experiment: ...
def load_genome(path: str | PathLike) -> Genome: ...
def parse_genome(text: str, source: str = "<string>") -> Genome: ...
def random_genome(seed: int, index: int = 0) -> Genome: ...
def seed_trial(experiment: Experiment, trial: int) -> Genome: ...
def mutate(genome: Genome, experiment: Experiment, seed: int) -> Genome: ...
def crossover(a: Genome, b: Genome, experiment: Experiment, seed: int) -> Genome: ...
def plugins() -> list[dict]: ...
def skipped_plugins() -> list[str]: ...
def load_plugins(dir: str | PathLike) -> list[dict]: ...
def evaluate(genome: Genome, experiment: Experiment, seed: int | None = None) -> Evaluation: ...
def evaluate_many(
    genomes: Sequence[Genome],
    experiment: Experiment,
    seeds: int | Iterable[int] | None = None,
    threads: int | None = None,
) -> dict[str, np.ndarray | list[str]]: ...
def body_shape(genome: Genome, experiment: Experiment) -> BodyShape: ...
def assay(
    genome: Genome,
    experiment: Experiment,
    placements: int = 40,
    seed: int = 1,
    eval_seed: int | None = None,
    min_reach: float = 0.5,
    min_advantage: float = 0.25,
    min_travel: float = 1.0,
    min_lengths: float = 2.0,
    max_lengths: float = 4.0,
    experiment_geometry: bool = False,
    forage_tests: int = 4,
) -> Assay: ...
def robustness(
    genome: Genome,
    experiment: Experiment,
    sweep: str,
    draws: int = 5,
    placements: int = 40,
    seed: int = 1,
    eval_seed: int | None = None,
) -> Robustness: ...
def replay(
    genome: Genome, experiment: Experiment, seed: int | None = None, stride: int = 1
) -> Replay: ...
def set_threads(n: int) -> None: ...
