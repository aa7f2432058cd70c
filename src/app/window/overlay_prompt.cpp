#include "app/window/overlay_prompt.h"

#include <imgui.h>
#include <imgui_internal.h>  // ClosePopupToLevel: Esc closes whatever popup is open

namespace qs::app {

namespace {
constexpr const char* kPrompt = "Unsaved edits";
}  // namespace

void close_popups_if_asked(WindowState& s) {
  if (!s.want_close_popups) return;
  s.want_close_popups = false;
  if (ImGui::GetCurrentContext()->OpenPopupStack.Size > 0) ImGui::ClosePopupToLevel(0, true);
}

void draw_quit_prompt(WindowState& s) {
  if (s.quit.prompt && !ImGui::IsPopupOpen(kPrompt)) ImGui::OpenPopup(kPrompt);
  const ImGuiViewport* vp = ImGui::GetMainViewport();
  ImGui::SetNextWindowPos(ImVec2(vp->Size.x * 0.5f, vp->Size.y * 0.5f), ImGuiCond_Always, ImVec2(0.5f, 0.5f));
  const ImGuiWindowFlags flags =
      ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoSavedSettings;
  if (ImGui::BeginPopupModal(kPrompt, nullptr, flags)) {
    if (!s.quit.prompt) {
      ImGui::CloseCurrentPopup();  // answered by a key or the script hook
    } else {
      ImGui::TextUnformatted("The keyframe table has edits that are not saved.");
      if (!s.quit.clip.empty())
        ImGui::Text("Save them before opening the clip %s?", s.quit.clip.c_str());
      else
        ImGui::TextUnformatted(s.quit.asked == ExitReason::kClosed ? "Save them before closing the window?"
                                                                   : "Save them before quitting?");
      if (ImGui::Button("Save", ImVec2(90, 0))) answer_prompt(s, PromptAnswer::kSave);
      ImGui::SameLine();
      if (ImGui::Button("Discard", ImVec2(90, 0))) answer_prompt(s, PromptAnswer::kDiscard);
      ImGui::SameLine();
      if (ImGui::Button("Cancel", ImVec2(90, 0))) answer_prompt(s, PromptAnswer::kCancel);
      if (ImGui::IsItemHovered()) ImGui::SetTooltip("keep running (Esc)");
    }
    ImGui::EndPopup();
  }
  s.quit.shown = ImGui::IsPopupOpen(kPrompt);
  s.popup_open = ImGui::IsPopupOpen("", ImGuiPopupFlags_AnyPopupId | ImGuiPopupFlags_AnyPopupLevel);
}

}  // namespace qs::app
