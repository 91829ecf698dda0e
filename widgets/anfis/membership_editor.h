#pragma once
// The membership-function editor: one plot per input of an ANFIS model's membership functions,
// whose handles the user drags with the mouse (issue 20: out of the ANFIS dock).

#include <QPointF>
#include <QString>
#include <QWidget>
#include <vector>

#include "model/anfis.h"

class QCustomPlot;
class QMouseEvent;
class QVBoxLayout;

namespace airmotor {

/// One input's membership functions as the editor shows them.
struct MembershipInput {
  std::vector<Membership> memberships;  ///< not empty
  /// The input's range (a .fis file's Range); the x axis spans it plus 5 % either side. When
  /// either end is not finite, from the first MF's p[0] - 1 to the last MF's p[2] + 1.
  double low = 0.0;
  double high = 1.0;
  QString label;  ///< the x axis's label (the regressor and its unit)
};

/// The membership functions of each input, one plot per input in a scroll area, each MF with
/// handles: a bell's or Gaussian's centre and width (and a bell's slope), a triangle's or
/// trapezoid's corners. Dragging a handle with the left button changes the editor's copy of that
/// MF (kept valid by Membership::constrain) and emits membershipEdited() at every move; where the
/// edits go (undo, the model) is the owner's business. Elsewhere the left button pans the plot;
/// the context menu exports it.
class MembershipEditor : public QWidget {
  Q_OBJECT

 public:
  explicit MembershipEditor(QWidget* parent = nullptr);

  /// Replaces the plots by `count` new ones (0: none), empty until setInput() draws them; a drag
  /// in progress is dropped without dragFinished().
  void setInputCount(int count);
  /// Draws input `input` (0 <= input < plotCount()): its MFs over its range, with their handles.
  void setInput(int input, MembershipInput in);
  int plotCount() const { return int(plots_.size()); }
  /// The plot of input `input` (0 <= input < plotCount()); the editor owns it.
  QCustomPlot* plot(int input) const;
  /// Input `input`'s MFs as shown (with the edits of a drag).
  const std::vector<Membership>& memberships(int input) const;
  /// Where handle `handle` of MF `mf` of input `input` is drawn, in the plot's pixels; the
  /// indices must exist (handles of a bell: centre, width, slope; of a Gaussian: centre, width;
  /// of a triangle or trapezoid: its corners from left to right).
  QPointF handlePosition(int input, int mf, int handle) const;

 signals:
  /// The left button grabbed a handle of MF `mf` of input `input`: a drag begins.
  void dragStarted(int input, int mf);
  /// A drag moved MF `mf` of input `input`: it is now `membership` (valid).
  void membershipEdited(int input, int mf, const airmotor::Membership& membership);
  /// The button was released: the drag that dragStarted() announced ended (whether or not the
  /// MF changed).
  void dragFinished(int input, int mf);

 private:
  struct Drag {
    int input = -1;
    int mf = -1;
    int handle = -1;
  };
  void draw(int input);
  void press(int input, QMouseEvent* event);
  void move(int input, QMouseEvent* event);
  void release(int input, QMouseEvent* event);

  QVBoxLayout* plotLayout_;
  std::vector<QCustomPlot*> plots_;
  std::vector<MembershipInput> inputs_;
  Drag drag_;
};

}  // namespace airmotor
