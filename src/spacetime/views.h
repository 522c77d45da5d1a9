// The views this folder adds to a game, after the game's own ones, and what the view and
// projection keys do while one of them is shown.
//
// A game keeps one `added_views`; when its own view cycle would wrap to its first view it calls
// next() instead, and shows its own first view again when next() returns false. While an added
// view is shown, the projection key calls toggle_projection(): the spacetime views switch
// between the ship's eye and the outside camera, the H^3 dual view between perspective and the
// Klein ball (each view keeps its own choice). None of this is part of the simulation.
#pragma once

#include "spacetime/diagram.h"

namespace spacetime {

class added_views {
public:
    // `ball`: the second added view is the H^3 dual view, whose projection is the Klein ball.
    explicit added_views(int count, bool ball = false) : count_(count), ball_(ball) {}

    // 0 while the game's own view is shown, else 1..count.
    int shown() const { return shown_; }
    // Steps to the next added view; false (and 0) after the last one.
    bool next();
    void show(int which) { shown_ = which >= 0 && which <= count_ ? which : 0; }
    void toggle_projection();
    // Back to the game's own view with the settings' options.
    void reset(const shell::settings& s);

    options opts;
    bool klein_ball = false;  // H^3 dual view: the Klein ball seen from outside, else perspective

private:
    int count_;
    bool ball_;
    int shown_ = 0;
};

}  // namespace spacetime
