"""cv::sec from Python: load a thesis scene and the ontology, plan, round-trip the YAML, bad input."""
import pytest

from backend import error, module, data_path

sec = module("sec")


def load_ontology():
    return sec.Ontology_load(data_path("sec/ontology.yml"))


def test_scene_is_read_as_written_in_the_file():
    s = sec.readScene(data_path("sec/scenario2_pick_and_place.yml"))
    assert s.size() == 5
    assert [o.name for o in s.objects] == ["table", "red_apple", "green_apple", "cutting_board", "plate"]
    assert list(s.supports) == [0]
    assert s.find("plate") == 4 and s.find("banana") == -1
    assert s.sem.at(1, 3) == sec.REL_TOUCHING and s.sem.at(1, 2) == sec.REL_NOT_TOUCHING
    assert list(s.sem.rows())[3] == "T T T 3 N"


def test_scene_text_round_trip():
    s = sec.readScene(data_path("sec/scenario2_pick_and_place.yml"))
    text = sec.formatScene(s)
    again = sec.parseScene(text, "memory")
    assert sec.formatScene(again) == text
    assert list(again.sem.rows()) == list(s.sem.rows())


def test_plan_empties_the_board_before_moving_it():
    # thesis scenario 2: both apples lie on the board, so they go to the table first (red apple, lower id, first)
    s = sec.readScene(data_path("sec/scenario2_pick_and_place.yml"))
    o = load_ontology()
    goal = sec.parseGoal("pick_and_place cutting_board plate", s, o)
    assert sec.formatGoal(goal, s, o) == "pick_and_place cutting_board plate"
    res = sec.planSec(s, o, goal)
    assert res.found() and res.expandedNodes > 0
    best = res.plans[0]
    assert [sec.formatStep(step, s, o) for step in best.steps] == [
        "pick_and_place red_apple table", "pick_and_place green_apple table", "pick_and_place cutting_board plate"]
    assert best.relationChanges == 6
    assert list(sec.formatPlan(s, o, best)) == [sec.formatStep(step, s, o) for step in best.steps]
    after = sec.predictScenes(s, o, best)
    assert len(after) == 3 and after[-1].sem.at(3, 4) == sec.REL_TOUCHING


def test_planner_options_limit_the_plan_length():
    s = sec.readScene(data_path("sec/scenario2_pick_and_place.yml"))
    o = load_ontology()
    goal = sec.parseGoal("pick_and_place cutting_board plate", s, o)
    opt = sec.PlannerOptions()
    assert opt.maxLength == 5
    opt.maxLength = 2
    assert not sec.planSec(s, o, goal, opt).found()


def test_bad_goal_names_the_offending_word():
    s = sec.readScene(data_path("sec/scenario2_pick_and_place.yml"))
    with pytest.raises(error) as e:
        sec.parseGoal("pick_and_place banana plate", s, load_ontology())
    assert "banana" in str(e.value)


def test_bad_scene_names_the_key():
    with pytest.raises(error) as e:
        sec.parseScene("objects: [t, x]\nsupports: [table]\ntouching: [\"t x\"]\n", "bad_scene.yml")
    assert "bad_scene.yml" in str(e.value) and "'supports'" in str(e.value)


def test_missing_file_is_an_error():
    with pytest.raises(error):
        sec.readScene(data_path("sec/no_such_scene.yml"))
